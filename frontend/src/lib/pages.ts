// HIL-Rand's page line and controls from the shown page and the session: a pure function.

import type { SessionState } from "../api/client";
import type { ShownState } from "./shownState";

export interface PageStatus {
  pageSize: number;
  /** "Page 2 of 19" */
  title: string;
  /** "Swarms 9–16 of 150" */
  range: string;
  /** How far through the swarms, 0..1. */
  fraction: number;
  canNext: boolean;
  canBack: boolean;
}

export function pageStatus(st: ShownState, s: SessionState): PageStatus {
  const samples = Number(s.params.samples ?? 150);
  const pageSize = Number(s.params.page_size ?? 8);
  const pages = s.progress.generations_total ?? 1;
  const page = st.shown ?? 0;
  const first = page * pageSize + 1;
  const last = Math.min(samples, first + st.tiles.length - 1);
  return {
    pageSize,
    title: `Page ${page + 1} of ${pages}`,
    range: `Swarms ${first}–${last} of ${samples}`,
    fraction: st.shown === null ? 0 : last / samples,
    canNext: st.shown !== null && page + 1 < pages,
    canBack: st.shown !== null && Boolean(s.can_back),
  };
}
