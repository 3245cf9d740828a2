import { describe, expect, it } from "vitest";
import { FALLBACK_OPTIONS, MODE_FIELDS, modeFields, paramSummary, sessionBody, type ServerOptions } from "./sessionOptions";

const SERVER: ServerOptions = {
  ...FALLBACK_OPTIONS,
  representations: [
    { name: "handcrafted-aware", available: true, reason: null, dim: 15, type_aware: true },
    { name: "learned", available: true, reason: null, dim: 5, type_aware: false },
    { name: "resnet", available: false, reason: "needs PyTorch", dim: 512, type_aware: false },
    { name: "fancy", available: true, reason: null, dim: 7, type_aware: true },
  ],
  clustering_methods: ["kmedoids", "dbscan"],
  limits: { ...FALLBACK_OPTIONS.limits, population: [3, 50] },
};

describe("sessionBody", () => {
  it("fills the paper's defaults", () => {
    expect(sessionBody("hil-ns", {}, 2)).toEqual({ mode: "hil-ns", seed: 0, representation: "handcrafted-aware", population: 100, generations: 50, n_agents: 24, steps: 1200, taxonomy_id: 2 });
    expect(sessionBody("automated", {}, null)).toMatchObject({ k: 20, samples: 5000, clustering: "kmedoids", source: "novelty" });
    expect(sessionBody("hil-rand", {}, null)).toMatchObject({ samples: 150 });
    expect(sessionBody("swarm-chemistry", {}, null)).toEqual({ mode: "swarm-chemistry", seed: 0, n_agents: 24, steps: 1200 });
  });
  it("reads typed values and names the bad field", () => {
    expect(sessionBody("hil-ns", { population: "12", seed: "7" }, null)).toMatchObject({ population: 12, seed: 7 });
    expect(() => sessionBody("hil-ns", { population: "1" }, null)).toThrow(/Population must be between 2 and 1000, got 1/);
    expect(() => sessionBody("hil-ns", { seed: "1.5" }, null)).toThrow(/Seed must be a whole number/);
    expect(() => sessionBody("automated", { clustering: "dbscan" }, null)).toThrow(/Clustering must be one of kmedoids/);
    expect(() => sessionBody("automated", { k: "30", samples: "20" }, null)).toThrow(/must not exceed the archive size 20/);
  });
  it("has a field spec for every mode option", () => {
    expect(MODE_FIELDS["hil-ns"].map((f) => f.name)).toContain("representation");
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
  });
});
