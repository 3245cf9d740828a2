import { describe, expect, it } from "vitest";
import openapi from "../api/openapi.json";
import { fieldsOf, modeFields, paramSummary, sessionBody, type ServerOptions } from "./sessionOptions";

function field(obj: unknown, key: string): unknown {
  return obj !== null && typeof obj === "object" ? Reflect.get(obj, key) : undefined;
}

/** Each mode's defaults as the server documents them (its request schemas), like /api/options. */
function documentedDefaults(): ServerOptions["defaults"] {
  const out: ServerOptions["defaults"] = {};
  const models = { "hil-ns": "HilNsCreate", "swarm-chemistry": "ChemistryCreate", "hil-rand": "HilRandCreate", automated: "AutomatedCreate" };
  for (const [mode, model] of Object.entries(models)) {
    const props = field(field(openapi.components.schemas, model), "properties");
    const entries = props !== null && typeof props === "object" ? Object.entries(props) : [];
    out[mode] = Object.fromEntries(entries.map(([k, p]) => [k, field(p, "default")]).filter(([, d]) => d !== undefined && d !== null));
  }
  return out;
}

const BASE: ServerOptions = {
  modes: ["hil-ns", "swarm-chemistry", "hil-rand", "automated"],
  representations: [
    { name: "handcrafted-aware", available: true, reason: null, dim: 15, type_aware: true },
    { name: "handcrafted", available: true, reason: null, dim: 5, type_aware: false },
  ],
  default_representation: "handcrafted-aware",
  clustering_methods: ["kmedoids", "hierarchical", "spectral"],
  sources: ["novelty", "random"],
  shows: ["most-novel", "new-to-you"],
  suggestion_modes: ["prior", "own", "off"],
  limits: { population: [2, 1000], generations: [1, 500], steps: [1, 20000], agents: [2, 200], k: [2, 100], samples: [1, 100000], novelty_k: [1, 100], seed: [0, 2 ** 32 - 1], lookahead: [0, 5], page_size: [1, 64], top: [1, 20], label_length: 80, note_length: 2000, name_length: 120, labels_per_taxonomy: 500 },
  defaults: documentedDefaults(),
};
const FIELDS = modeFields(BASE);

const SERVER: ServerOptions = {
  ...BASE,
  representations: [
    { name: "handcrafted-aware", available: true, reason: null, dim: 15, type_aware: true },
    { name: "learned", available: true, reason: null, dim: 5, type_aware: false },
    { name: "resnet", available: false, reason: "needs PyTorch", dim: 512, type_aware: false },
    { name: "fancy", available: true, reason: null, dim: 7, type_aware: true },
  ],
  clustering_methods: ["kmedoids", "dbscan"],
  limits: { ...BASE.limits, population: [3, 50] },
};

describe("modeFields", () => {
  it("shows each mode's schema fields under the names the screens use", () => {
    const labels = (m: keyof typeof FIELDS) => FIELDS[m].map((f) => `${f.name}:${f.label}${f.advanced ? "+" : ""}`);
    expect(labels("hil-ns")).toEqual(["seed:Seed", "representation:Representation", "population:Population", "generations:Generations", "show:Show+", "learn_from_labels:Learn from my labels+", "suggestions:Label suggestions+", "n_agents:Agents+", "steps:Steps per run+"]);
    expect(labels("swarm-chemistry")).toEqual(["seed:Seed", "vary_types:Let types be added or removed", "suggestions:Label suggestions+", "n_agents:Agents+", "steps:Steps per run+"]);
    expect(labels("hil-rand")).toEqual(["seed:Seed", "samples:Swarms", "suggestions:Label suggestions+", "n_agents:Agents+", "steps:Steps per run+"]);
    expect(labels("automated")).toEqual(["seed:Seed", "source:Archive", "representation:Representation", "clustering:Clustering", "k:Clusters (k)", "samples:Archive size", "population:Population+", "learn_from_labels:Learn from my labels+", "suggestions:Label suggestions+", "n_agents:Agents+", "steps:Steps per run+"]);
    expect(labels("guided")).toEqual(["seed:Seed", "representation:Representation", "pool_size:Swarms to explore", "rounds:Rounds", "block:Exploration block+", "chooser:How rounds are chosen+", "blocks_per_round:New blocks per round+", "suggestions:Label suggestions+", "n_agents:Agents+", "steps:Steps per run+"]);
    expect(FIELDS.guided.find((f) => f.name === "pool_size")!.help).toMatch(/explored in the background/);
    const chooser = FIELDS.guided.find((f) => f.name === "chooser")!;
    expect([chooser.kind, chooser.choices!.map((c) => c.value)]).toEqual(["select", ["coverage", "typical"]]);
    expect(chooser.help).toMatch(/nothing seen covers/);
  });

  it("takes types, limits and choices from the OpenAPI document", () => {
    const props = field(field(openapi.components.schemas, "HilNsCreate"), "properties");
    const show = FIELDS["hil-ns"].find((f) => f.name === "show")!;
    expect(show.kind).toBe("select");
    expect(show.choices!.map((c) => c.value)).toEqual(field(field(props, "show"), "enum"));
    expect(FIELDS["hil-ns"].find((f) => f.name === "learn_from_labels")!.kind).toBe("bool");
    const steps = fieldsOf({ ...BASE, limits: {} as ServerOptions["limits"] }, "hil-ns").find((f) => f.name === "steps")!;
    expect([steps.kind, steps.min, steps.max]).toEqual(["int", field(field(props, "steps"), "minimum"), field(field(props, "steps"), "maximum")]);
  });

  it("shows a field the backend adds, under its title with its description, and hides the server's own", () => {
    const schemas = {
      "hil-rand": {
        properties: {
          mode: { type: "string", const: "hil-rand" },
          seed: { type: "integer", minimum: 0, maximum: 9, default: 0 },
          page_size: { type: "integer", minimum: 1, maximum: 64, default: 8 },
          jitter: { type: "integer", minimum: 0, maximum: 5, default: 1, title: "Jitter", description: "how much the swarms shake" },
          palette: { anyOf: [{ type: "string", enum: ["warm", "cold"] }, { type: "null" }], default: "warm", title: "Palette" },
        },
      },
    };
    const fields = fieldsOf({ ...BASE, defaults: {} }, "hil-rand", schemas);
    expect(fields.map((f) => f.name)).toEqual(["seed", "jitter", "palette"]);
    expect(fields[1]).toMatchObject({ label: "Jitter", kind: "int", min: 0, max: 5, default: 1, help: "how much the swarms shake" });
    expect(fields[2]).toMatchObject({ label: "Palette", kind: "select", default: "warm" });
    expect(fields[2].choices!.map((c) => c.value)).toEqual(["warm", "cold"]);
    expect(() => fieldsOf(BASE, "automated", schemas)).toThrow(/no create-request schema for mode automated/);
  });
});

describe("sessionBody", () => {
  it("fills the paper's defaults", () => {
    expect(sessionBody("hil-ns", {}, 2, FIELDS["hil-ns"])).toEqual({ mode: "hil-ns", seed: 0, representation: "handcrafted-aware", population: 100, generations: 50, n_agents: 24, steps: 1200, taxonomy_id: 2, show: "most-novel", learn_from_labels: false, suggestions: "prior" });
    expect(sessionBody("hil-ns", { show: "new-to-you", learn_from_labels: "yes", suggestions: "own" }, null, FIELDS["hil-ns"])).toMatchObject({ show: "new-to-you", learn_from_labels: true, suggestions: "own" });
    expect(() => sessionBody("hil-ns", { learn_from_labels: "maybe" }, null, FIELDS["hil-ns"])).toThrow(/Learn from my labels must be yes or no/);
    expect(sessionBody("automated", {}, null, FIELDS.automated)).toMatchObject({ k: 20, samples: 5000, clustering: "kmedoids", source: "novelty" });
    expect(sessionBody("hil-rand", {}, null, FIELDS["hil-rand"])).toMatchObject({ samples: 150 });
    expect(sessionBody("swarm-chemistry", {}, null, FIELDS["swarm-chemistry"])).toEqual({ mode: "swarm-chemistry", seed: 0, vary_types: false, n_agents: 24, steps: 1200, suggestions: "prior" });
    const vary = FIELDS["swarm-chemistry"].find((f) => f.name === "vary_types")!;
    expect(vary).toMatchObject({ kind: "bool", checkbox: true, default: false });
    expect(sessionBody("swarm-chemistry", { vary_types: "yes" }, null, FIELDS["swarm-chemistry"])).toMatchObject({ vary_types: true });
  });
  it("reads typed values and names the bad field", () => {
    expect(sessionBody("hil-ns", { population: "12", seed: "7" }, null, FIELDS["hil-ns"])).toMatchObject({ population: 12, seed: 7 });
    expect(() => sessionBody("hil-ns", { population: "1" }, null, FIELDS["hil-ns"])).toThrow(/Population must be between 2 and 1000, got 1/);
    expect(() => sessionBody("hil-ns", { seed: "1.5" }, null, FIELDS["hil-ns"])).toThrow(/Seed must be a whole number/);
    expect(() => sessionBody("automated", { clustering: "dbscan" }, null, FIELDS.automated)).toThrow(/Clustering must be one of kmedoids/);
    expect(() => sessionBody("automated", { k: "30", samples: "20" }, null, FIELDS.automated)).toThrow(/must not exceed the archive size 20/);
  });
  it("has a field spec for every mode option", () => {
    expect(FIELDS["hil-ns"].map((f) => f.name)).toContain("representation");
  });
  it("takes the defaults from the schema, the server's where it gives one", () => {
    const noDefaults = { ...BASE, defaults: {} };
    expect(sessionBody("hil-ns", {}, null, modeFields(noDefaults)["hil-ns"])).toMatchObject({ seed: 0, population: 100, generations: 50, show: "most-novel" });
    const other = { ...BASE, defaults: { ...BASE.defaults, "hil-ns": { ...BASE.defaults["hil-ns"], population: 7 } } };
    expect(modeFields(other)["hil-ns"].find((f) => f.name === "population")?.default).toBe(7);
  });
  it("offers what the server registered, unavailable ones disabled with the reason", () => {
    const fields = modeFields(SERVER);
    const rep = fields["hil-ns"].find((f) => f.name === "representation")!;
    expect(rep.choices!.map((c) => [c.value, c.disabled])).toEqual([
      ["handcrafted-aware", false],
      ["learned", false],
      ["resnet", true],
      ["fancy", false],
    ]);
    expect(rep.choices![2]).toMatchObject({ label: "ResNet18 features (512-d) — not available here", reason: "needs PyTorch" });
    expect(rep.choices![3].label).toBe("fancy (7-d, type-aware)");
    const clustering = fields.automated.find((f) => f.name === "clustering")!;
    expect(clustering.choices!.map((c) => c.label)).toEqual(["k-medoids", "dbscan"]);
    const body = sessionBody("automated", { clustering: "dbscan", representation: "learned" }, null, fields.automated);
    expect(body).toMatchObject({ clustering: "dbscan", representation: "learned" });
    expect(() => sessionBody("hil-ns", { representation: "resnet" }, null, fields["hil-ns"])).toThrow(/Representation “resnet” cannot run on this server: needs PyTorch/);
    expect(() => sessionBody("hil-ns", { representation: "nope" }, null, fields["hil-ns"])).toThrow(/must be one of handcrafted-aware, learned, fancy, got "nope"/);
  });
  it("takes the limits from the server", () => {
    const fields = modeFields(SERVER)["hil-ns"];
    expect(fields.find((f) => f.name === "population")).toMatchObject({ min: 3, max: 50 });
    expect(() => sessionBody("hil-ns", { population: "60" }, null, fields)).toThrow(/Population must be between 3 and 50, got 60/);
  });
  it("summarises a session's options", () => {
    expect(paramSummary("hil-ns", { population: 100, generations: 50, representation: "handcrafted-aware", n_agents: 24, steps: 300 })).toBe("population 100 · 50 generations · handcrafted-aware · 300 steps");
    expect(paramSummary("guided", { pool_size: 2000, rounds: 100, representation: "ssl-aware", n_agents: 24, steps: 1200 })).toBe("2000 explored · 100 rounds · ssl-aware");
    expect(paramSummary("hil-rand", { samples: 150, model: "three-types", n_agents: 24, steps: 1200 })).toBe("model three-types · 150 swarms");
    expect(paramSummary("swarm-chemistry", { model: "three-types", vary_types: true, n_agents: 24, steps: 1200 })).toBe("model three-types · types vary");
    expect(paramSummary("swarm-chemistry", { n_agents: 24, steps: 1200 })).toBe("");
    expect(paramSummary("hil-rand", { samples: 150, model: { name: "mine" }, n_agents: 24, steps: 1200 })).toBe("a model of its own · 150 swarms");
  });
});
