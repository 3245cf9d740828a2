import { describe, expect, it } from "vitest";
import { compactJson, definitionLayout, definitionSummary, ModelDefinitionError, parseDefinition } from "./modelDefinition";
import { linkPath, readLink, type LinkRules } from "./shareLink";
import { GENE_NAMES } from "./genome";

/** docs/capability-models.md's example model file. */
const FOV3 = {
  version: 1,
  name: "three-types-fov",
  n_types: 3,
  n_agents: 30,
  splits: [[10, 10, 10], [20, 5, 5], [5, 20, 5], [5, 5, 20]],
  sensors: [{ kind: "fov", half_angle: 0.3, range: 200, sees: 2, false_positive: 0.1, false_negative: 0.05 }],
  world: 500,
};
const TWO_SENSOR = { name: "mine", n_types: 1, n_agents: 12, splits: [[12]], sensors: [{ kind: "line-of-sight" }, { kind: "line-of-sight" }], angle_genes: [1], angle_values: [0.5, -0.5, 0] };
const RULES: LinkRules = { seed: [0, 4294967295], agents: [2, 200], steps: [1, 20000], defaults: { agents: 24, steps: 1200 } };

describe("a model given as JSON", () => {
  it("has the backend's layout: 14 genes for three types and one sensor", () => {
    const l = definitionLayout(FOV3);
    expect([l.nTypes, l.nStates, l.nAgents, l.names.length]).toEqual([3, 2, 30, 14]);
    expect(l.names.slice(-2)).toEqual(["t0_fraction", "t1_fraction"]);
    expect(definitionLayout({ ...FOV3, n_types: 2, splits: [[15, 15]] }).names).toEqual([...GENE_NAMES]);
  });
  it("reads angle genes and their sorted values", () => {
    const l = definitionLayout(TWO_SENSOR);
    expect(l.names).toEqual(["t0_s0_left", "t0_s0_right", "t0_s1_left", "t0_s1_right", "t0_s2_left", "t0_s2_right", "t0_s3_left", "t0_s3_right", "sensor1_angle"]);
    expect(l.angles).toEqual([-0.5, 0, 0.5]);
    const s = definitionSummary(TWO_SENSOR, l);
    expect([s.name, s.preset, s.n_sensors, s.type_colours]).toEqual(["mine", false, 2, ["#d55e00"]]);
  });
  it("names what cannot be read", () => {
    expect(() => definitionLayout({ ...FOV3, n_types: 5 })).toThrow(/n_types must be a whole number from 1 to 4/);
    expect(() => definitionLayout({ ...FOV3, sensors: [] })).toThrow(ModelDefinitionError);
    expect(() => parseDefinition("{nope")).toThrow(/not JSON/);
    expect(parseDefinition("three-types")).toBeNull();
  });
  it("writes compact JSON with sorted keys, as the backend's links", () => {
    expect(compactJson({ b: [1, { d: null, c: "x" }], a: 0.5 })).toBe('{"a":0.5,"b":[1,{"c":"x","d":null}]}');
  });
  it("opens a link that carries the model's JSON, and writes it back", () => {
    const genome = [1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 1, 0.7, 0.5, -0.5, 1 / 3, 1 / 3];
    const { link, problems } = readLink({ model: compactJson(FOV3), genome: genome.join(","), agents: "30" }, RULES, null);
    expect(problems).toEqual([]);
    expect([link.model, link.agents, link.genome]).toEqual(["three-types-fov", 30, genome]);
    expect(link.definition).toEqual(FOV3);
    const again = readLink(Object.fromEntries(new URL(linkPath(link), "http://x").searchParams), RULES, null);
    expect(again.problems).toEqual([]);
    expect(again.link.genome).toEqual(genome);
    const bad = readLink({ model: '{"n_types": 9}' }, RULES, null);
    expect(bad.problems[0].message).toContain("not a capability model's JSON: n_types must be");
  });
});
