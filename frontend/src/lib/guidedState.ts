// Guided's screen state beside the shown tiles: the one selected swarm (what S saves and M asks
// "more like this" of), the round being chosen, the message about a refused key; pure steps
// between its values, and what the screen says about a round and each tile's reason.

import type { SessionState, Tile } from "../api/client";
import { NOTHING_SHOWN, showing, type ShownState } from "./shownState";

export interface GuidedState extends ShownState {
  /** The shown round's number as a person counts (1-based). */
  roundNumber: number | null;
  /** The selected tile (0-based), or null. */
  selected: number | null;
  /** The round the server is choosing (after N or M), until it is shown. */
  waitingFor: number | null;
  /** Why a key or button was refused ("" when nothing was). */
  message: string;
  /** Next, more like this or back is in flight. */
  acting: boolean;
}

export const NO_GUIDED: GuidedState = { ...NOTHING_SHOWN, roundNumber: null, selected: null, waitingFor: null, message: "", acting: false };

export type Reason = NonNullable<Tile["reason"]>;

/** The badge each reason shows on its tile (the sentence, ``reason_detail``, is the detail). */
export const REASON_BADGES: Record<Reason, string> = {
  unexplored: "Unexplored region",
  "near-saved": "Near the one you chose",
  interest: "You may like it",
};

/** A tile's reason as the screen shows it: the badge and the sentence behind it. */
export function tileReason(t: Tile): { reason: Reason | "none"; badge: string; detail: string } {
  if (!t.reason) return { reason: "none", badge: "", detail: "" };
  const badge = REASON_BADGES[t.reason];
  return { reason: t.reason, badge, detail: t.reason_detail || badge };
}

/** Select swarm ``i`` (0-based); selecting the selected one again deselects it. */
export function selected(st: GuidedState, i: number): GuidedState {
  if (i < 0 || i >= st.tiles.length) return { ...st, message: `There is no swarm ${i + 1}; swarms are 1 to ${st.tiles.length}.` };
  return { ...st, selected: st.selected === i ? null : i, message: "" };
}

/** S or M without a selected swarm: refused with a message saying what to do. */
export function needsSelection(st: GuidedState, action: "save" | "more"): GuidedState | null {
  if (st.selected !== null) return null;
  const what = action === "save" ? "then S to save it" : "then M for more like it";
  return { ...st, message: `Select a swarm first (1-${st.tiles.length || 8}), ${what}.` };
}

/** Round ``round`` (0-based) with its tiles and what was saved from it is on screen. */
export function showingRound(st: GuidedState, round: number, tiles: readonly Tile[], saved: ReadonlyMap<number, string>): GuidedState {
  return { ...showing(st, round, tiles, saved), roundNumber: round + 1, selected: null, waitingFor: null, message: "" };
}

/** The server is choosing round ``round`` (0-based); the shown tiles stay until it is ready. */
export function choosing(st: GuidedState, round: number): GuidedState {
  return { ...st, waitingFor: round };
}

/** Whether the session's shown round is its latest one ("more like this" asks about that one). */
export function atLatest(s: SessionState): boolean {
  return s.generation === s.progress.generations_done - 1;
}

/** What the buttons may do now, from the session and the screen's state. */
export function guidedControls(st: GuidedState, s: SessionState): { save: boolean; more: boolean; next: boolean; back: boolean } {
  const idle = st.shown !== null && !st.loading && !st.acting && st.waitingFor === null && !s.pending;
  const total = s.progress.generations_total;
  const hasNext = total === null || s.generation + 1 < total;
  return { save: idle && st.selected !== null, more: idle && st.selected !== null && atLatest(s) && hasNext, next: idle && hasNext, back: idle && s.can_back };
}

/** "Round 3 of 100" (or "Choosing round 4…" while the server chooses it). */
export function roundTitle(st: GuidedState, s: SessionState): string {
  if (st.waitingFor !== null) return `Choosing round ${st.waitingFor + 1}…`;
  if (st.roundNumber === null) return "";
  const total = s.progress.generations_total;
  return total ? `Round ${st.roundNumber} of ${total}` : `Round ${st.roundNumber}`;
}

/** "1,500 of 30,000 swarms explored": the background exploration of the session's pool. */
export function exploredText(s: SessionState): string {
  const done = s.progress.simulations_done;
  const pool = Number(s.params.pool_size);
  const block = Number(s.params.block);
  // the pool is rounded down to whole blocks (at least one), as the server explores it
  const total = pool > 0 && block > 0 ? Math.max(1, Math.floor(pool / block)) * block : NaN;
  const n = (x: number) => x.toLocaleString("en");
  return Number.isFinite(total) ? `${n(done)} of ${n(total)} swarms explored` : `${n(done)} swarms explored`;
}

/** The fraction of the pool explored (0..1) for the progress bar; 0 when unknown. */
export function exploredFraction(s: SessionState): number {
  const pool = Number(s.params.pool_size);
  const block = Number(s.params.block);
  if (!(pool > 0 && block > 0)) return 0;
  return Math.min(1, s.progress.simulations_done / (Math.max(1, Math.floor(pool / block)) * block));
}

/** "Selected: swarm 3", or what to do. */
export function selectionText(st: GuidedState): string {
  return st.selected === null ? `Select a swarm (1-${st.tiles.length || 8}) to save it or see more like it.` : `Selected: swarm ${st.selected + 1}`;
}
