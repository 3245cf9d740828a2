import { describe, expect, it } from "vitest";
import { countsByMode, foundLabels, groupByLabel, UNLABELLED } from "./taxonomy";

const D = (id: number, label: string, session_id: number | null = null, mode: string | null = null) => ({ id, label, session_id, mode });

describe("groupByLabel", () => {
  it("follows the taxonomy's label order, then unknown labels, then the unlabelled", () => {
    const groups = groupByLabel([D(1, "Eye"), D(2, ""), D(3, "Zed"), D(4, "Flail"), D(5, "Eye")], ["Flail", "Eye", "Spiral"]);
    expect(groups.map((g) => [g.label, g.discoveries.map((d) => d.id)])).toEqual([
      ["Flail", [4]],
      ["Eye", [1, 5]],
      ["Zed", [3]],
      [UNLABELLED, [2]],
    ]);
  });
  it("keeps empty labels when asked", () => {
    expect(groupByLabel([], ["A", "B"], true).map((g) => g.label)).toEqual(["A", "B"]);
  });
});

describe("foundLabels and countsByMode", () => {
  it("collects labels case-insensitively", () => {
    expect(foundLabels([D(1, "Eye"), D(2, "")])).toEqual(new Set(["eye"]));
  });
  it("counts per session and mode within one taxonomy", () => {
    const sessions = [
      { id: 1, mode: "hil-ns", taxonomy_id: 1, discovery_count: 4, seed: 0 },
      { id: 2, mode: "hil-ns", taxonomy_id: 1, discovery_count: 6, seed: 1 },
      { id: 3, mode: "hil-rand", taxonomy_id: 1, discovery_count: 2, seed: 0 },
      { id: 4, mode: "hil-ns", taxonomy_id: 2, discovery_count: 9, seed: 0 },
    ];
    const c = countsByMode(sessions, 1, ["hil-ns", "swarm-chemistry", "hil-rand"]);
    expect(c.map((g) => [g.mode, g.sessions.map((s) => s.count), g.mean])).toEqual([
      ["hil-ns", [4, 6], 5],
      ["swarm-chemistry", [], 0],
      ["hil-rand", [2], 2],
    ]);
  });
});
