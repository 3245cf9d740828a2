import { describe, expect, it } from "vitest";
import { archivePoints, runKey } from "./mapPoints";

const G = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7, -0.8, 0.25];
const entry = (generation: number, seed: number, cluster: number | null = null, novelty: number | null = 1.5) => ({
  generation,
  genome: G,
  seed,
  vector: [generation, seed],
  novelty,
  cluster,
});

describe("archivePoints", () => {
  it("groups by generation and rings the saved discoveries with their label", () => {
    const pts = archivePoints([entry(0, 1), { ...entry(2, 7), gif_url: "/api/renders/x.gif" }], [{ genome: [...G], seed: 7, label: "Milling" }], "generation");
    expect(pts.map((p) => [p.group, p.saved])).toEqual([
      [0, false],
      [2, true],
    ]);
    expect(pts[1].title).toBe("generation 3 · novelty 1.5 · saved as “Milling”");
    expect(pts[1].gifUrl).toBe("/api/renders/x.gif");
    expect(pts[0].gifUrl).toBeUndefined();
    expect(pts[1].vector).toEqual([2, 7]);
  });
  it("groups by cluster and says when there is none yet", () => {
    const pts = archivePoints([entry(0, 1, 3, null), entry(0, 2, null, null)], [], "cluster");
    expect(pts.map((p) => [p.group, p.title])).toEqual([
      [3, "cluster 4"],
      [0, "not clustered yet"],
    ]);
  });
  it("tells runs apart by seed and genome", () => {
    expect(runKey(1, G)).not.toBe(runKey(2, G));
    expect(runKey(1, G)).toBe(runKey(1, G.map((g) => g + 1e-9)));
  });
});
