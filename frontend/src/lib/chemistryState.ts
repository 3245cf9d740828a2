// Swarm Chemistry's screen state beside the shown tiles: the selection, the message about it,
// the tree of generations; pure steps between its values.

import { HistoryTree } from "./history";
import { canAdvance, toggleTile } from "./selection";
import { NOTHING_SHOWN, showing, type ShownState } from "./shownState";
import type { Tile } from "../api/client";

export interface ChemistryState extends ShownState {
  /** The shown node's generation number (depth + 1). */
  shownNumber: number | null;
  selected: readonly number[];
  /** Why a selection or an Advance was refused ("" when nothing was). */
  message: string;
  tree: HistoryTree;
  /** Advance, Back, Skip or a jump in the tree is in flight. */
  acting: boolean;
}

export const NO_CHEMISTRY: ChemistryState = { ...NOTHING_SHOWN, shownNumber: null, selected: [], message: "", tree: new HistoryTree(), acting: false };

/** Toggle swarm ``i``: the new state, and whether that tile's selection changed (to log it). */
export function toggled(st: ChemistryState, i: number): { state: ChemistryState; changed: boolean } {
  const r = toggleTile(st.selected, i, st.tiles.length);
  const changed = st.selected.includes(i) !== r.selected.includes(i);
  return { state: { ...st, selected: r.selected, message: r.refused ?? "" }, changed };
}

/** Advance asked for: refused with a message unless 1 or 2 swarms are selected. */
export function advanceRefused(st: ChemistryState): ChemistryState | null {
  return canAdvance(st.selected) ? null : { ...st, message: "Select 1 or 2 swarms first, then Advance." };
}

/** A new node is on screen: its tiles, nothing selected. */
export function showingNode(st: ChemistryState, node: number, generationNumber: number, tiles: readonly Tile[]): ChemistryState {
  return { ...showing(st, node, tiles, st.saved), shownNumber: generationNumber, selected: [] };
}

/** "Selected: swarms 2 and 5", or what to do. */
export function selectionText(selected: readonly number[]): string {
  return selected.length ? `Selected: swarm${selected.length > 1 ? "s" : ""} ${selected.map((t) => t + 1).join(" and ")}` : "Select 1 or 2 swarms to advance.";
}
