import { describe, expect, it } from "vitest";
import { formatGenome, GenomeParseError, parseGenome } from "./genome";

describe("parseGenome", () => {
  it("reads the paper's notation with a fraction for eta", () => {
    const g = parseGenome("[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24]");
    expect(g.slice(0, 8)).toEqual([0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5]);
    expect(g[8]).toBeCloseTo(1 / 3, 12);
  });
  it("reads space-separated genomes", () => {
    expect(parseGenome("-0.9 -0.8 -0.8 -1. -0.6 -1. 0.9 -0.7 6/24")[8]).toBe(0.25);
  });
  it("refuses bad genomes with the gene named", () => {
    expect(() => parseGenome("0,0,0")).toThrow(/exactly 9 genes/);
    expect(() => parseGenome("0,0,0,0,0,0,0,1.5,0.5")).toThrow(/gene 7 \(vB_r1\)/);
    expect(() => parseGenome("0,0,0,0,0,0,0,0,1")).toThrow(GenomeParseError);
    expect(() => parseGenome("0,x,0,0,0,0,0,0,0.5")).toThrow(/gene 1/);
  });
});

describe("formatGenome", () => {
  it("round-trips", () => {
    const text = "[0.0, 0.5, 0.6, -0.1, 0.3, 0.7, 0.6, 0.0, 8/24]";
    expect(formatGenome(parseGenome(text))).toBe(text);
  });
});

describe("agentCounts and genomeParam", () => {
  it("matches the backend's rounding and clamping", async () => {
    const { agentCounts } = await import("./genome");
    expect(agentCounts(8 / 24, 24)).toEqual([8, 16]);
    expect(agentCounts(0.001, 24)).toEqual([1, 23]);
    expect(agentCounts(0.999, 10)).toEqual([9, 1]);
  });
  it("writes a genome into a URL value parseGenome reads back", async () => {
    const { genomeParam } = await import("./genome");
    const g = [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24];
    expect(genomeParam(g)).toBe("[0.9,1.0,0.7,0.7,0.9,-0.7,1.0,0.8,8/24]");
    expect(parseGenome(genomeParam(g))).toEqual(g);
  });
});
