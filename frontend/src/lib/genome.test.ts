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

describe("genomes of any capability model", () => {
  const three = async () => {
    const { THREE } = await import("./testModels");
    const { layoutOf } = await import("./models");
    return layoutOf(THREE);
  };
  it("reads, checks and writes a three-type genome by its layout", async () => {
    const { checkGenome, typeCounts } = await import("./genome");
    const l = await three();
    const g = parseGenome("[1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 8/24, 8/24]", l);
    expect(g).toHaveLength(14);
    expect(formatGenome(g, l)).toBe("[1.0, 0.7, 0.5, -0.5, 1.0, 0.7, 0.5, -0.5, 1.0, 0.7, 0.5, -0.5, 8/24, 8/24]");
    expect(typeCounts(g, l)).toEqual([8, 8, 8]);
    expect(() => checkGenome(g.slice(0, 9), l)).toThrow(/exactly 14 genes \[t0_s0_left/);
    expect(() => parseGenome("1,0,0,0,0,0,0,0,0,0,0,0,0.5,0.5", l)).toThrow(/gene 13 \(t1_fraction\): the type fractions add up to 1 here.*type C takes the rest/);
    expect(() => parseGenome("1,0,0,0,0,0,0,0,0,0,0,2,0.2,0.5", l)).toThrow(/gene 11 \(t2_s1_right\) is a wheel velocity in \[-1, 1\]/);
  });
  it("counts as the backend: round half to even, each later type keeps one agent", async () => {
    const { typeCounts } = await import("./genome");
    const l = await three();
    const wheels = Array(12).fill(0);
    expect(typeCounts([...wheels, 0.5 / 24, 2.5 / 24], l)).toEqual([1, 2, 21]);
    expect(typeCounts([...wheels, 0.99, 0.005], l)).toEqual([22, 1, 1]);
  });
  it("checks a two-sensor genome's angle gene and names its states", async () => {
    const { checkGenome, geneDescription, stateDescription, exampleGenome } = await import("./genome");
    const angles = Array.from({ length: 15 }, (_, k) => ((k - 7) * Math.PI) / 8);
    const l = { names: [...[0, 1, 2, 3].flatMap((s) => [`t0_s${s}_left`, `t0_s${s}_right`]), "sensor1_angle"], nTypes: 1, nStates: 4, nAgents: 24, wheel: [-1, 1], angles };
    expect(() => checkGenome([0, 0, 0, 0, 0, 0, 0, 0, 3], l)).toThrow(/gene 8 \(sensor1_angle\) is sensor 1's mounting angle/);
    expect(checkGenome(exampleGenome(l), l)).toHaveLength(9);
    expect(geneDescription(6, l)).toBe("type A, left wheel, sensor 0 and sensor 1 see an agent");
    expect(stateDescription(2, 4)).toBe("sensor 1 sees an agent");
    expect(geneDescription(8, l)).toBe("sensor 1's mounting angle (radians)");
  });
  it("keeps the paper's layout the default, as before", async () => {
    const { PAPER_LAYOUT, exampleGenome, EXAMPLE_GENOME } = await import("./genome");
    const text = "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]";
    expect(formatGenome(parseGenome(text, PAPER_LAYOUT), PAPER_LAYOUT)).toBe(text);
    expect(exampleGenome(PAPER_LAYOUT)).toEqual(EXAMPLE_GENOME);
  });
});
