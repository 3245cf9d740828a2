import { describe, expect, it } from "vitest";
import { cellColour, cellTitle, heatMap, type RobustnessCell } from "./robustness";

const cell = (n: number, fp: number, delay: number, same: number): RobustnessCell => ({
  n_agents: n, false_positive: fp, false_negative: fp, gain_spread: 0, delay, runs: 10, same, share: same / 10, low: 0.1, high: 0.9,
});

describe("robustness heat map", () => {
  it("puts each perturbation on a row and each size in a column", () => {
    const map = heatMap([cell(24, 0, 0, 10), cell(12, 0, 0, 5), cell(24, 0.05, 2, 3), cell(12, 0.05, 2, 0)]);
    expect(map.sizes).toEqual([12, 24]);
    expect(map.rows.map((r) => r.label)).toEqual(["no noise · exact gains · no delay", "noise 5 % / 5 % · exact gains · delay 2"]);
    expect(map.rows[0].cells.map((c) => c?.same)).toEqual([5, 10]);
    expect(map.rows[1].cells.map((c) => c?.same)).toEqual([0, 3]);
  });

  it("leaves a hole where the grid has no condition", () => {
    const map = heatMap([cell(12, 0, 0, 1), cell(48, 0, 1, 2)]);
    expect(map.rows[0].cells[1]).toBeNull();
    expect(map.rows[1].cells[0]).toBeNull();
  });

  it("says the runs and the interval on hover, and colours from red to green", () => {
    expect(cellTitle(cell(24, 0.05, 2, 9))).toBe("N = 24, noise 5 % / 5 % · exact gains · delay 2: 9 of 10 runs kept the behaviour (90 %), 95 % CI 10 % – 90 %");
    expect(cellColour(0)).toBe("hsl(0, 60%, 84%)");
    expect(cellColour(1)).toBe("hsl(120, 60%, 84%)");
  });
});
