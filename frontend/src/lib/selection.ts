// Swarm Chemistry tile selection: at most 2 of 8 tiles; Advance needs 1 or 2.

export const MAX_SELECTED = 2;

export interface ToggleResult {
  selected: number[];
  /** Set when the toggle was refused (a third selection); the selection is unchanged. */
  refused: string | null;
}

/** Toggle tile ``tile`` (0-based) in ``selected``; a third selection is refused with a message. */
export function toggleTile(selected: readonly number[], tile: number, nTiles = 8): ToggleResult {
  if (!Number.isInteger(tile) || tile < 0 || tile >= nTiles) {
    return { selected: [...selected], refused: `there is no swarm ${tile + 1}; swarms are 1 to ${nTiles}` };
  }
  if (selected.includes(tile)) return { selected: selected.filter((t) => t !== tile), refused: null };
  if (selected.length >= MAX_SELECTED) {
    const shown = selected.map((t) => t + 1).join(" and ");
    return {
      selected: [...selected],
      refused: `At most ${MAX_SELECTED} swarms can be selected (swarms ${shown} are); deselect one first.`,
    };
  }
  return { selected: [...selected, tile], refused: null };
}

export function canAdvance(selected: readonly number[]): boolean {
  return selected.length >= 1 && selected.length <= MAX_SELECTED;
}
