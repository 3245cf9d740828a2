import { describe, expect, it } from "vitest";
import { MODE_FIELDS, paramSummary, sessionBody } from "./sessionOptions";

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
  it("summarises a session's options", () => {
    expect(paramSummary("hil-ns", { population: 100, generations: 50, representation: "handcrafted-aware", n_agents: 24, steps: 300 })).toBe("population 100 · 50 generations · handcrafted-aware · 300 steps");
  });
});
