import { describe, expect, it } from "vitest";
import { EXAMPLE_GENOME, toGenome } from "./genome";
import { formLink, linkGenome, linkPath, linkQuery, linkUrl, readLink, type LinkRules, type RunLink } from "./shareLink";

const RULES: LinkRules = { seed: [0, 4294967295], agents: [2, 200], steps: [1, 20000], defaults: { agents: 24, steps: 1200 } };

/** What the browser hands the playground for a link: its query as a record. */
function queryOf(path: string): Record<string, string> {
  const out: Record<string, string> = {};
  new URL(path, "http://x").searchParams.forEach((v, k) => (out[k] = v));
  return out;
}

function roundTrip(link: RunLink): RunLink {
  const { link: back, problems } = readLink(queryOf(linkPath(link)), RULES);
  expect(problems).toEqual([]);
  return back;
}

describe("share links", () => {
  it("write the genome readably and read back the very same numbers", () => {
    const link: RunLink = { model: "paper", genome: toGenome([0.9, 1, 0.7, 0.7, 0.9, -0.7, 1, 0.8, 8 / 24]), seed: 7, agents: 48, steps: 600, name: "" };
    expect(linkQuery(link)).toBe("model=paper&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24&seed=7&agents=48&steps=600");
    expect(roundTrip(link)).toEqual(link);
    expect(linkUrl("http://127.0.0.1:8000/", link)).toBe(`http://127.0.0.1:8000${linkPath(link)}`);
  });

  it("round-trip any floats, an eta that is no k/24, the largest seed and a name", () => {
    const genome = toGenome([0.1 + 0.2, -1 / 3, 1e-7, -0.123456789012345, 1, -1, 0, 0.35, 0.3141592653589793]);
    const link: RunLink = { model: "paper", genome, seed: 4294967295, agents: 2, steps: 20000, name: "Eye & more / 50%" };
    const back = roundTrip(link);
    expect(back).toEqual(link);
    back.genome.forEach((g, i) => expect(Object.is(g, genome[i])).toBe(true));
    expect(linkGenome(genome).endsWith(",0.3141592653589793")).toBe(true);
  });

  it("read old links (the paper's notation, no model) without complaint", () => {
    const { link, problems } = readLink({ genome: "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]", seed: "1" }, RULES);
    expect(problems).toEqual([]);
    expect([link.model, link.seed, link.agents, link.steps]).toEqual(["paper", 1, 24, 1200]);
    expect(link.genome).toEqual(EXAMPLE_GENOME);
  });

  it("name each bad parameter with what is allowed and fall back to a valid run", () => {
    const { link, problems } = readLink({ model: "robots", genome: "0.5,0.5", seed: "-3", agents: "500", steps: "1.5" }, RULES);
    expect(problems.map((p) => p.param)).toEqual(["model", "genome", "seed", "agents", "steps"]);
    expect(problems[0].message).toContain('model must be one of: paper');
    expect(problems[1].message).toMatch(/genome is not valid .*exactly 9 genes/);
    expect(problems[2].message).toContain('seed must be an integer in [0, 4294967295], got "-3"; showing seed 0');
    expect(problems[3].message).toContain('agents must be an integer in [2, 200], got "500"; showing agents 24');
    expect(problems[4].message).toContain('steps must be an integer in [1, 20000], got "1.5"');
    expect(link).toEqual({ model: "paper", genome: EXAMPLE_GENOME, seed: 0, agents: 24, steps: 1200, name: "" });
  });

  it("make a link of a form only while every value is valid", () => {
    expect(formLink(EXAMPLE_GENOME, "3", "24", "300", "", RULES)?.seed).toBe(3);
    expect(formLink(EXAMPLE_GENOME, "", "24", "300", "", RULES)).toBeNull();
    expect(formLink(EXAMPLE_GENOME, "3", "1", "300", "", RULES)).toBeNull();
  });
});
