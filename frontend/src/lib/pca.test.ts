import { describe, expect, it } from "vitest";
import { fitPoints, nearestPoint, pca2d } from "./pca";

describe("pca2d", () => {
  it("finds the direction of largest spread first", () => {
    // Points along y = 2x with a little spread across it.
    const rows = [-2, -1, 0, 1, 2].flatMap((t) => [
      [t, 2 * t + 0.1],
      [t, 2 * t - 0.1],
    ]);
    const { points, explained } = pca2d(rows, false);
    expect(explained[0]).toBeGreaterThan(0.99);
    const xs = points.map((p) => p[0]);
    // The first component orders the points along the line.
    expect(xs[0]).toBeLessThan(xs[8]);
    // (-2, -3.9) projected on about (1, 2) / sqrt(5) (the offsets tilt it very slightly).
    expect(xs[0]).toBeCloseTo(-9.8 / Math.sqrt(5), 3);
  });
  it("is repeatable and handles constant columns, one row and no rows", () => {
    const rows = [
      [1, 5, 0],
      [2, 5, 1],
      [3, 5, 0],
    ];
    expect(pca2d(rows)).toEqual(pca2d(rows));
    expect(pca2d(rows).points.every((p) => p.every(Number.isFinite))).toBe(true);
    expect(pca2d([[1, 2]]).points).toEqual([[0, 0]]);
    expect(pca2d([])).toEqual({ points: [], explained: [0, 0] });
  });
  it("refuses ragged rows", () => {
    expect(() => pca2d([[1, 2], [3]])).toThrow(/every row needs 2 values/);
  });
});

describe("fitPoints and nearestPoint", () => {
  it("fits into the box with y up and finds the clicked point", () => {
    const fitted = fitPoints([[0, 0], [10, 5]], 100, 60, 10);
    expect(fitted).toEqual([[10, 50], [90, 10]]);
    expect(nearestPoint(fitted, 88, 12)).toBe(1);
    expect(nearestPoint(fitted, 50, 30)).toBe(-1);
  });
});
