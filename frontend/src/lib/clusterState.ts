// Automated's screen state: the cluster representatives on show, which one is in focus and
// the labels saved for them; pure steps between its values.

import type { SessionState } from "../api/client";
import { NOTHING_SHOWN, savedAs, type ShownState } from "./shownState";

export interface ClusterState extends ShownState {
  /** The representative in focus (0-based). */
  index: number;
  /** The representatives arrived and their first GIFs are loaded. */
  started: boolean;
  reclustering: boolean;
}

export const NO_CLUSTERS: ClusterState = { ...NOTHING_SHOWN, index: 0, started: false, reclustering: false };

/** Focus representative ``i`` (kept inside the representatives). */
export function focus(st: ClusterState, i: number): ClusterState {
  const j = Math.min(st.tiles.length - 1, Math.max(0, i));
  return j === st.index || j < 0 ? st : { ...st, index: j };
}

/** The next (``d`` = 1) or previous (-1) representative. */
export function step(st: ClusterState, d: number): ClusterState {
  return focus(st, st.index + d);
}

/** The focused representative was saved as ``label``: focus the next one not labelled yet. */
export function labelledFocus(st: ClusterState, label: string): ClusterState {
  const next = st.shown === null ? st : savedAs(st, st.shown, st.index, label);
  const open = next.tiles.findIndex((_, i) => i > next.index && !next.saved.has(i));
  return open >= 0 ? { ...next, index: open } : next;
}

/** A re-cluster answered: the representatives are new, loaded and shown from the first. */
export function reclustered(): ClusterState {
  return NO_CLUSTERS;
}

/** The heading of the archive's progress while it is built (queued, simulated, clustered). */
export function buildingText(s: Pick<SessionState, "params" | "progress">): string {
  const p = s.progress;
  const samples = Number(s.params.samples ?? 0);
  if (p.phase === "clustering") return `Clustering ${samples} behaviours into k = ${s.params.k} with ${s.params.clustering}…`;
  if (p.phase === "queued") {
    const n = p.queue_position ?? 0;
    return `Queued behind ${n} other search${n === 1 ? "" : "es"}; the archive starts after ${n === 1 ? "it" : "them"}`;
  }
  return `Simulating the archive: ${p.simulations_done} of ${samples} swarms`;
}
