import { describe, expect, it } from "vitest";
import type { Tile } from "../api/client";
import { leaving, loadingNext, NOTHING_SHOWN, refreshed, savedAs, showing, staying, suggestionsArrived } from "./shownState";

const tile = (k: string, label?: string): Tile => ({ key: k, gif_url: `/g/${k}.gif`, suggestions: label ? [{ label, p: 0.9 }] : [] }) as unknown as Tile;

describe("shown tiles", () => {
  it("goes from nothing through loading to a shown generation, ready", () => {
    const st = showing(loadingNext(NOTHING_SHOWN), 4, [tile("a")], new Map([[0, "Snake"]]));
    expect(st).toMatchObject({ shown: 4, loading: false, ready: true });
    expect(st.saved.get(0)).toBe("Snake");
  });

  it("is not ready while a move is asked for, and ready again when it fails", () => {
    const st = showing(NOTHING_SHOWN, 0, [tile("a")], new Map());
    expect(leaving(st).ready).toBe(false);
    expect(staying(leaving(st)).ready).toBe(true);
  });

  it("takes fresher tiles of the same generation, and no other's", () => {
    const st = loadingNext(showing(NOTHING_SHOWN, 2, [tile("a")], new Map()));
    expect(refreshed(st, 2, [tile("a", "Ring")]).tiles[0].suggestions).toHaveLength(1);
    expect(refreshed(st, 3, [tile("b")]).tiles[0].key).toBe("a");
    expect(refreshed(st, 3, null).loading).toBe(false);
  });

  it("keeps a save only for the generation still shown", () => {
    const st = showing(NOTHING_SHOWN, 2, [tile("a"), tile("b")], new Map());
    expect(savedAs(st, 2, 1, "Ring").saved.get(1)).toBe("Ring");
    expect(savedAs(st, 1, 1, "Ring")).toBe(st);
  });

  it("merges label suggestions pushed for the shown generation", () => {
    const st = showing(NOTHING_SHOWN, 2, [tile("a"), tile("b")], new Map());
    const got = suggestionsArrived(st, 2, [tile("b", "Ring")]);
    expect(got.tiles[1].suggestions).toHaveLength(1);
    expect(got.tiles[0]).toBe(st.tiles[0]);
    expect(suggestionsArrived(st, 5, [tile("b", "Ring")])).toBe(st);
  });
});
