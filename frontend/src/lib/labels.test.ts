import { describe, expect, it } from "vitest";
import type { Tile } from "../api/client";
import { filterLabels, labelError, labelOptions, moveHighlight, pickerChoices, suggestionText, withSuggestions } from "./labels";

const LABELS = ["Nested Cycles", "Eye", "Cyclic Pursuit", "Milling", "Mill-Followers", "Milling + Disp.", "Dispersal"];

describe("filterLabels", () => {
  it("ranks prefix matches, then word starts, then substrings", () => {
    expect(filterLabels(LABELS, "mill")).toEqual(["Milling", "Mill-Followers", "Milling + Disp."]);
    expect(filterLabels(LABELS, "disp")).toEqual(["Dispersal", "Milling + Disp."]);
    expect(filterLabels(LABELS, "cycl")).toEqual(["Cyclic Pursuit", "Nested Cycles"]);
    expect(filterLabels(LABELS, "ye")).toEqual(["Eye"]);
  });
  it("puts the exact label before longer ones that start with it", () => {
    expect(filterLabels(["Aggregation + Disp.", "Mill", "Aggregation"], "aggregation")).toEqual(["Aggregation", "Aggregation + Disp."]);
    expect(labelOptions(["Milling + Disp.", "Milling"], " Milling ")[0]).toEqual({ label: "Milling", isNew: false });
  });
  it("returns every label for an empty query, in order", () => {
    expect(filterLabels(LABELS, "  ")).toEqual(LABELS);
  });
});

describe("labelOptions", () => {
  it("offers a new label when the text matches no label exactly", () => {
    const opts = labelOptions(LABELS, "  zig   zag ");
    expect(opts).toEqual([{ label: "zig zag", isNew: true }]);
  });
  it("does not offer a new label for an existing one in another case", () => {
    const opts = labelOptions(LABELS, "eye");
    expect(opts).toEqual([{ label: "Eye", isNew: false }]);
  });
});

describe("labelError and moveHighlight", () => {
  it("names what is wrong with a label", () => {
    expect(labelError("  ")).toMatch(/at least one character/);
    expect(labelError("x".repeat(81))).toMatch(/at most 80 characters, this one has 81/);
    expect(labelError("Eye")).toBeNull();
  });
  it("wraps around and starts at the ends", () => {
    expect(moveHighlight(-1, 1, 3)).toBe(0);
    expect(moveHighlight(-1, -1, 3)).toBe(2);
    expect(moveHighlight(2, 1, 3)).toBe(0);
    expect(moveHighlight(0, -1, 3)).toBe(2);
    expect(moveHighlight(0, 1, 0)).toBe(-1);
  });
});

describe("suggested labels", () => {
  it("come first with nothing typed, the taxonomy's labels after them", () => {
    const opts = labelOptions(["Milling", "Dispersal", "Random"], "", [
      { label: "Dispersal", confidence: 0.8, source: "taxonomy" },
      { label: "Snake", confidence: 0.1, source: "gallery" },
    ]);
    expect(opts.map((o) => [o.label, o.isNew, o.suggested?.confidence ?? null])).toEqual([
      ["Dispersal", false, 0.8],
      ["Snake", true, 0.1],
      ["Milling", false, null],
      ["Random", false, null],
    ]);
    expect(suggestionText({ confidence: 0.834, source: "gallery" })).toBe("83 % · paper's gallery");
  });
  it("give way to what is typed", () => {
    const opts = labelOptions(["Milling", "Dispersal"], "mil", [{ label: "Dispersal", confidence: 0.8, source: "taxonomy" }]);
    expect(opts.map((o) => o.label)).toEqual(["Milling", "mil"]);
  });
});

describe("withSuggestions", () => {
  const tile = (key: string, tileNo: number): Tile => ({ key, gif_url: `/g/${key}`, png_url: `/p/${key}`, tile: tileNo, genome: [0.1], seed: tileNo, n_agents: 24, steps: 1200, score: null, suggestions: [] });
  it("gives each shown tile the suggestions of the same render and leaves the others alone", () => {
    const shown = [tile("a", 0), tile("b", 1), tile("c", 2)];
    const fresh = [{ ...tile("b", 1), suggestions: [{ label: "Milling", confidence: 0.8, source: "gallery" as const }] }, tile("z", 7)];
    const out = withSuggestions(shown, fresh);
    expect(out.map((t) => (t.suggestions ?? []).map((s) => s.label))).toEqual([[], ["Milling"], []]);
    expect(out[0]).toBe(shown[0]);
    expect(shown[1].suggestions).toEqual([]); // a new array: the shown one is not changed
  });
});

describe("pickerChoices", () => {
  const labels = ["Dispersal", "Disk", "Ring"];
  it("highlights nothing before typing, the first match after", () => {
    expect(pickerChoices(labels, [], { text: "", highlight: -1, message: "" }).highlight).toBe(-1);
    const got = pickerChoices(labels, [], { text: "dis", highlight: -1, message: "" });
    expect(got.options[0].label).toBe("Dispersal");
    expect(got.highlight).toBe(0);
  });
  it("keeps the highlight inside the choices", () => {
    expect(pickerChoices(labels, [], { text: "ring", highlight: 5, message: "" }).highlight).toBe(0);
  });
  it("highlights the server's suggestion so Enter accepts it", () => {
    const got = pickerChoices(labels, [{ label: "Ring", confidence: 0.8, source: "taxonomy" }] as never, { text: "", highlight: -1, message: "" });
    expect([got.options[0].label, got.highlight]).toEqual(["Ring", 0]);
  });
});
