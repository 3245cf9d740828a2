import { describe, expect, it } from "vitest";
import { formatModelGenome, modelGenomeParam } from "./gallery";

describe("a model gallery's genomes", () => {
  it("shows every gene of a three-types genome, its fractions as counts of 24", () => {
    const g = [0.9, -0.4, 1.0, 0.4, 0.9, 0.7, -1.0, -0.2, -0.9, -0.4, -0.3, 0.6, 1 / 6, 0.5];
    expect(formatModelGenome(g, 24)).toBe("[0.9, -0.4, 1.0, 0.4, 0.9, 0.7, -1.0, -0.2, -0.9, -0.4, -0.3, 0.6, 4/24, 0.5]");
  });
  it("shows the two-sensor angle gene to 4 decimals and links it at full precision", () => {
    const g = [1.0, -0.8, -0.6, 1.0, -0.9, 0.4, 0.1, 0.7, (-7 * Math.PI) / 8];
    expect(formatModelGenome(g, 24)).toMatch(/, -2\.7489\]$/);
    const back = JSON.parse(modelGenomeParam(g)) as number[];
    expect(back).toEqual(g);
  });
});
