// The state every tile screen keeps about what is on screen, and the pure steps between its
// values: a generation (or page) is loading, is shown, is saved into, is refreshed by a newer
// copy of the same session state. The screens add their own fields beside it.

import type { Tile } from "../api/client";
import { withSuggestions } from "./labels";

export interface ShownState {
  /** The generation (HIL-NS, Automated), tree node (Chemistry) or page (HIL-Rand) shown. */
  shown: number | null;
  tiles: readonly Tile[];
  /** tile -> label saved from the shown generation. */
  saved: ReadonlyMap<number, string>;
  /** The next generation is being loaded (its GIFs preloaded); the controls wait. */
  loading: boolean;
  /** The shown tiles are the current ones (the tests' and screenshots' "ready" mark). */
  ready: boolean;
}

export const NOTHING_SHOWN: ShownState = { shown: null, tiles: [], saved: new Map(), loading: false, ready: false };

/** A move was asked for: the shown tiles are about to be replaced. */
export function leaving<S extends ShownState>(st: S): S {
  return { ...st, ready: false };
}

/** The move failed: the shown tiles stay the current ones. */
export function staying<S extends ShownState>(st: S): S {
  return { ...st, ready: true };
}

/** A new generation is on its way (its GIFs load while the old ones keep playing). */
export function loadingNext<S extends ShownState>(st: S): S {
  return { ...st, loading: true };
}

/** Generation ``shown`` with its tiles and the labels already saved from it is on screen. */
export function showing<S extends ShownState>(st: S, shown: number, tiles: readonly Tile[], saved: ReadonlyMap<number, string>): S {
  return { ...st, shown, tiles, saved, loading: false, ready: true };
}

/** The same generation again (a reload, an action's answer): keep its fresher tiles. */
export function refreshed<S extends ShownState>(st: S, generation: number, tiles: readonly Tile[] | null): S {
  const fresh = tiles !== null && generation === st.shown ? tiles : st.tiles;
  return { ...st, tiles: fresh, loading: false };
}

/** Tile ``tile`` of ``generation`` was saved as ``label`` (ignored once another is shown). */
export function savedAs<S extends ShownState>(st: S, generation: number, tile: number, label: string): S {
  if (st.shown !== generation) return st;
  return { ...st, saved: new Map(st.saved).set(tile, label) };
}

/** A suggestions-ready event: the shown tiles' label suggestions arrived. */
export function suggestionsArrived<S extends ShownState>(st: S, generation: number, tiles: readonly Tile[]): S {
  if (st.shown !== generation) return st;
  return { ...st, tiles: withSuggestions(st.tiles, tiles) };
}
