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

describe("share links of other capability models", () => {
  const models = async () => {
    const { THREE } = await import("./testModels");
    return { default: "paper", models: [THREE] };
  };
  const genome = [1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 4 / 24, 12 / 24];

  it("carry model= and read the genome by that model's layout", async () => {
    const list = await models();
    const { layoutOf } = await import("./models");
    const link = formLink(genome, "3", "24", "600", "", RULES, { name: "three-types", layout: layoutOf(list.models[0]) });
    expect(link).not.toBeNull();
    expect(linkQuery(link!)).toBe("model=three-types&genome=1,0.7,0.5,-0.5,1,0.7,0.5,-0.5,1,0.7,0.5,-0.5,4/24,12/24&seed=3&agents=24&steps=600");
    const { link: back, problems } = readLink(queryOf(linkPath(link!)), RULES, list);
    expect(problems).toEqual([]);
    expect([back.model, back.genome, back.agents]).toEqual(["three-types", genome, 24]);
  });

  it("name a genome that does not fit its model, an unknown model and a wrong N", async () => {
    const list = await models();
    const paper9 = "0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24";
    const r = readLink({ model: "three-types", genome: paper9, agents: "48" }, RULES, list);
    expect(r.problems.map((p) => p.param)).toEqual(["genome", "agents"]);
    expect(r.problems[0].message).toMatch(/not valid for the model three-types: a genome has exactly 14 genes \[t0_s0_left, /);
    expect(r.problems[1].message).toContain("agents is set by the model three-types (N = 24)");
    expect([r.link.model, r.link.genome.length]).toEqual(["three-types", 14]);
    const u = readLink({ model: "five-types", genome: paper9 }, RULES, list);
    expect(u.problems[0].message).toContain('model must be one of: three-types (paper: the paper\'s two-type swarm), got "five-types"');
    expect(u.link.model).toBe("paper");
  });

  it("refuse another model's genome in a paper link", () => {
    const r = readLink({ model: "paper", genome: genome.join(",") }, RULES);
    expect(r.problems[0].param).toBe("genome");
    expect(r.problems[0].message).toMatch(/exactly 9 genes/);
  });
});
