import { describe, expect, it } from "vitest";
import type { SessionState, Tile } from "../api/client";
import { atLatest, choosing, exploredFraction, exploredText, guidedControls, NO_GUIDED, needsSelection, roundTitle, selected, selectionText, showingRound, tileReason } from "./guidedState";
import { loadingNext } from "./shownState";

const tiles = Array.from({ length: 8 }, (_, k) => ({ key: `t${k}`, gif_url: `/g/${k}.gif`, reason: k < 2 ? "near-saved" : "unexplored", reason_detail: k < 2 ? `close to your “Zig Zag” (${k})` : null }) as Tile);
const shown = showingRound(NO_GUIDED, 2, tiles, new Map([[4, "Ring"]]));

function session(patch: Partial<SessionState> = {}, progress: Partial<SessionState["progress"]> = {}): SessionState {
  return {
    generation: 2,
    pending: false,
    can_back: true,
    params: { pool_size: 2050, block: 100 },
    progress: { generations_done: 3, generations_total: 100, simulations_done: 700, phase: "ready", ...progress },
    ...patch,
  } as SessionState;
}

describe("guided state", () => {
  it("shows a round with nothing selected and its 1-based number", () => {
    expect(shown).toMatchObject({ shown: 2, roundNumber: 3, selected: null, ready: true, loading: false, waitingFor: null });
    expect(shown.saved.get(4)).toBe("Ring");
    expect(showingRound(selected(shown, 3), 3, tiles, new Map()).selected).toBeNull();
  });

  it("selects one swarm, another replaces it, the same again deselects", () => {
    expect(selected(shown, 3).selected).toBe(3);
    expect(selected(selected(shown, 3), 5).selected).toBe(5);
    expect(selected(selected(shown, 3), 3).selected).toBeNull();
    const none = selected(shown, 8);
    expect([none.selected, none.message]).toEqual([null, "There is no swarm 9; swarms are 1 to 8."]);
    expect(selected(none, 0).message).toBe("");
  });

  it("refuses save and more like this without a selection, saying what to do", () => {
    expect(needsSelection(shown, "save")?.message).toBe("Select a swarm first (1-8), then S to save it.");
    expect(needsSelection(shown, "more")?.message).toBe("Select a swarm first (1-8), then M for more like it.");
    expect(needsSelection(selected(shown, 1), "more")).toBeNull();
    expect(selectionText(shown)).toBe("Select a swarm (1-8) to save it or see more like it.");
    expect(selectionText(selected(shown, 6))).toBe("Selected: swarm 7");
  });

  it("allows more like this only on the latest round, and nothing while a round is chosen or loads", () => {
    const sel = selected(shown, 1);
    expect(guidedControls(sel, session())).toEqual({ save: true, more: true, next: true, back: true });
    expect(guidedControls(shown, session())).toEqual({ save: false, more: false, next: true, back: true });
    expect(atLatest(session({ generation: 1 }))).toBe(false);
    expect(guidedControls(sel, session({ generation: 1 })).more).toBe(false);
    expect(guidedControls(sel, session({ can_back: false })).back).toBe(false);
    const last = session({ generation: 99 }, { generations_done: 100 });
    expect(guidedControls(sel, last)).toMatchObject({ more: false, next: false, save: true });
    for (const busy of [choosing(sel, 3), loadingNext(sel), { ...sel, acting: true }]) {
      expect(guidedControls(busy, session())).toEqual({ save: false, more: false, next: false, back: false });
    }
    expect(guidedControls(sel, session({ pending: true })).next).toBe(false);
  });

  it("titles the round, or the one being chosen", () => {
    expect(roundTitle(shown, session())).toBe("Round 3 of 100");
    expect(roundTitle(choosing(shown, 3), session())).toBe("Choosing round 4…");
    expect(roundTitle(NO_GUIDED, session())).toBe("");
  });

  it("counts the explored swarms against the pool rounded down to whole blocks", () => {
    expect(exploredText(session())).toBe("700 of 2,000 swarms explored");
    expect(exploredFraction(session())).toBeCloseTo(0.35);
    expect(exploredText(session({ params: {} }))).toBe("700 swarms explored");
    expect(exploredFraction(session({ params: {} }))).toBe(0);
    expect(exploredFraction(session({}, { simulations_done: 5000 }))).toBe(1);
  });

  it("gives each tile its reason's badge and sentence (the badge when there is no sentence)", () => {
    expect(tileReason(tiles[0])).toEqual({ reason: "near-saved", badge: "Near the one you chose", detail: "close to your “Zig Zag” (0)" });
    expect(tileReason(tiles[5])).toEqual({ reason: "unexplored", badge: "Unexplored region", detail: "Unexplored region" });
    expect(tileReason({ ...tiles[5], reason: null } as Tile)).toEqual({ reason: "none", badge: "", detail: "" });
  });
});
