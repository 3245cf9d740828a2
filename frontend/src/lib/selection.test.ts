import { describe, expect, it } from "vitest";
import { canAdvance, toggleTile } from "./selection";

describe("toggleTile", () => {
  it("selects and deselects", () => {
    const a = toggleTile([], 3);
    expect(a).toEqual({ selected: [3], refused: null });
    expect(toggleTile(a.selected, 3)).toEqual({ selected: [], refused: null });
  });
  it("refuses a third selection with a message naming the selected swarms", () => {
    const r = toggleTile([0, 4], 6);
    expect(r.selected).toEqual([0, 4]);
    expect(r.refused).toMatch(/At most 2 swarms.*swarms 1 and 5/);
  });
  it("refuses tiles that do not exist", () => {
    expect(toggleTile([], 8).refused).toMatch(/no swarm 9/);
  });
});

describe("canAdvance", () => {
  it("needs 1 or 2 selected", () => {
    expect(canAdvance([])).toBe(false);
    expect(canAdvance([1])).toBe(true);
    expect(canAdvance([1, 2])).toBe(true);
    expect(canAdvance([1, 2, 3])).toBe(false);
  });
});
