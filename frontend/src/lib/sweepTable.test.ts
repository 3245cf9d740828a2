import { describe, expect, it } from "vitest";
import { cellHint, cellIndex, cellSession, cellValue, EMPTY_CELL, familyGroups, hasSweep, type SweepCellLike } from "./sweepTable";

const cell = (over: Partial<SweepCellLike> = {}): SweepCellLike => ({
  row: "novelty-agnostic",
  column: "handcrafted-kmedoids",
  mean: null,
  se: null,
  n: 0,
  labelled: 0,
  session_ids: [],
  unlabelled_session_ids: [],
  ...over,
});

describe("Table I", () => {
  it("groups consecutive columns of a family under one header", () => {
    const cols = ["handcrafted", "learned", "resnet"].flatMap((f) =>
      ["kmedoids", "hierarchical", "spectral"].map((m) => ({ key: `${f}-${m}`, family: f, family_title: f.toUpperCase() })),
    );
    expect(familyGroups(cols)).toEqual([
      { family: "handcrafted", title: "HANDCRAFTED", span: 3 },
      { family: "learned", title: "LEARNED", span: 3 },
      { family: "resnet", title: "RESNET", span: 3 },
    ]);
    expect(familyGroups([])).toEqual([]);
  });
  it("shows mean ± standard error with two decimals, a dash when nothing is labelled", () => {
    expect(cellValue(cell({ mean: 7.666666, se: 0.8819, n: 3, labelled: 3 }))).toBe("7.67 ± 0.88");
    expect(cellValue(cell({ mean: 2, se: 0, n: 3, labelled: 1 }))).toBe("2.00 ± 0.00");
    expect(cellValue(cell({ n: 3 }))).toBe(EMPTY_CELL);
    expect(cellValue(undefined)).toBe(EMPTY_CELL);
  });
  it("says how many of the cell's sessions are labelled", () => {
    expect(cellHint(cell({ n: 3, labelled: 1 }))).toBe("1/3 labelled");
    expect(cellHint(cell())).toBe("");
  });
  it("links a cell to a session still to label first", () => {
    expect(cellSession(cell({ session_ids: [4, 7, 9], unlabelled_session_ids: [7, 9] }))).toBe(7);
    expect(cellSession(cell({ session_ids: [4, 7], unlabelled_session_ids: [] }))).toBe(4);
    expect(cellSession(cell())).toBeNull();
  });
  it("indexes cells by row and column and knows when a sweep exists", () => {
    const a = cell({ n: 1 });
    const b = cell({ row: "random-aware", column: "learned-spectral" });
    const idx = cellIndex([a, b]);
    expect(idx.get("novelty-agnostic")?.get("handcrafted-kmedoids")).toBe(a);
    expect(idx.get("random-aware")?.get("learned-spectral")).toBe(b);
    expect(hasSweep([a, b])).toBe(true);
    expect(hasSweep([b])).toBe(false);
  });
});
