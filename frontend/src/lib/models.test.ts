import { describe, expect, it } from "vitest";
import type { ModelPublic, ModelsPublic } from "../api/models";
import { THREE } from "./testModels";
import { fieldsForModel, findModel, typesCanVary, layoutOf, legendEntries, modelChoices, PAPER_SUMMARY, runCounts, summaryOf, withModel } from "./models";
import type { FieldSpec } from "./sessionOptions";

const PAPER_PUBLIC: ModelPublic = { ...PAPER_SUMMARY, title: "the paper's", definition: {}, gene_names: ["vA_l0", "vA_r0", "vA_l1", "vA_r1", "vB_l0", "vB_r0", "vB_l1", "vB_r1", "eta"], wheel_range: [-1, 1], splits: [[12, 12]], angle_values: [], representations: [] };
const LIST: ModelsPublic = { default: "paper", models: [THREE, PAPER_PUBLIC] };

const FIELDS: FieldSpec[] = [
  { name: "representation", label: "Representation", kind: "select", default: "learned", choices: [{ value: "handcrafted-aware", label: "Handcrafted (15 features)" }, { value: "learned", label: "Learned" }] },
  { name: "n_agents", label: "Agents", kind: "int", default: 24, advanced: true },
  { name: "seed", label: "Seed", kind: "int", default: 0 },
];

describe("withModel", () => {
  it("leaves the paper's body exactly as it is", () => {
    const body = { mode: "hil-ns", seed: 0, n_agents: 24 };
    expect(withModel(body, "paper")).toBe(body);
    expect(withModel(body, undefined)).toBe(body);
    expect(JSON.stringify(withModel(body, "paper"))).toBe('{"mode":"hil-ns","seed":0,"n_agents":24}');
  });
  it("names another model and leaves its N to it", () => {
    expect(withModel({ mode: "hil-ns", seed: 0, n_agents: 24 }, "three-types")).toEqual({ mode: "hil-ns", seed: 0, model: "three-types" });
    expect(withModel({ mode: "hil-ns", seed: 0 }, "large", 96)).toEqual({ mode: "hil-ns", seed: 0, model: "large", n_agents: 96 });
  });
});

describe("fieldsForModel", () => {
  it("disables the representations the model cannot use, with the reason, and moves the default", () => {
    const f = fieldsForModel(FIELDS, THREE);
    const rep = f.find((x) => x.name === "representation")!;
    const learned = rep.choices!.find((c) => c.value === "learned")!;
    expect(learned.disabled).toBe(true);
    expect(learned.reason).toBe("trained on two-type captures");
    expect(learned.label).toMatch(/not for three-types: trained on two-type captures/);
    expect(rep.default).toBe("handcrafted-aware");
    expect(rep.choices![0].label).toBe("Handcrafted (20 features)");
    expect(f.map((x) => x.name)).toEqual(["representation", "seed"]);
  });
  it("changes nothing for the paper's model", () => {
    expect(fieldsForModel(FIELDS, PAPER_PUBLIC)).toEqual(FIELDS);
    expect(fieldsForModel(FIELDS, null)).toEqual(FIELDS);
  });
});

describe("vary_types (Swarm Chemistry)", () => {
  const VARY: FieldSpec = { name: "vary_types", label: "Let types be added or removed", kind: "bool", default: false, checkbox: true };
  const seesOne: ModelPublic = { ...THREE, name: "sees-one", definition: { sensors: [{ kind: "line-of-sight", sees: 0 }] } };
  const seesAll: ModelPublic = { ...THREE, definition: { sensors: [{ kind: "line-of-sight", sees: null }] } };
  it("is offered where the model's types can vary", () => {
    expect(typesCanVary(seesAll)).toBe(true);
    expect(typesCanVary(PAPER_PUBLIC)).toBe(true);
    expect(typesCanVary(null)).toBe(true); // not loaded yet: the server decides
    expect(fieldsForModel([...FIELDS, VARY], seesAll).map((x) => x.name)).toEqual(["representation", "seed", "vary_types"]);
    expect(fieldsForModel([...FIELDS, VARY], PAPER_PUBLIC)).toEqual([...FIELDS, VARY]);
  });
  it("is left out under a model with a sensor that sees one type only", () => {
    expect(typesCanVary(seesOne)).toBe(false);
    expect(fieldsForModel([...FIELDS, VARY], seesOne).map((x) => x.name)).toEqual(["representation", "seed"]);
  });
});

describe("summaries and legends", () => {
  it("reads a payload's model, and the paper's when there is none", () => {
    expect(summaryOf({ id: 1 })).toBe(PAPER_SUMMARY);
    expect(summaryOf({ model: THREE }).name).toBe("three-types");
    expect(summaryOf(null)).toBe(PAPER_SUMMARY);
  });
  it("gives three entries with three colours for three types, with counts", () => {
    const genome = [...Array(12).fill(0.5), 4 / 24, 12 / 24];
    const counts = runCounts(genome, THREE);
    expect(counts).toEqual([4, 12, 8]);
    const e = legendEntries(THREE, counts);
    expect(e.map((x) => x.letter)).toEqual(["A", "B", "C"]);
    expect(new Set(e.map((x) => x.colour)).size).toBe(3);
    expect(e.map((x) => x.count)).toEqual([4, 12, 8]);
  });
  it("counts the paper's runs at their own N and refuses a genome of another model", () => {
    expect(runCounts([0, 0, 0, 0, 0, 0, 0, 0, 1 / 3], PAPER_SUMMARY, 48)).toEqual([16, 32]);
    expect(runCounts([0, 0, 0], THREE)).toBeNull();
    expect(legendEntries(THREE, null).every((x) => x.count === null)).toBe(true);
  });
});

describe("the model list", () => {
  it("puts the default first and finds models by name", () => {
    expect(modelChoices(LIST).map((c) => c.value)).toEqual(["paper", "three-types"]);
    expect(modelChoices(null).map((c) => c.value)).toEqual(["paper"]);
    expect(modelChoices(LIST)[1].label).toBe("three-types — three behaviour types of 24 agents");
    expect(modelChoices({ default: "paper", models: [{ ...THREE, title: "three-types: 3 types, 24 agents" }] })[0].label).toBe("three-types: 3 types, 24 agents");
    expect(findModel(LIST, "three-types")).toBe(THREE);
    expect(findModel(LIST, "nope")).toBeNull();
  });
  it("gives a model's layout", () => {
    const l = layoutOf(THREE);
    expect([l.nTypes, l.nStates, l.nAgents, l.names.length]).toEqual([3, 2, 24, 14]);
  });
});
