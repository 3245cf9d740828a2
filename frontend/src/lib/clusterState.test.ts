import { describe, expect, it } from "vitest";
import type { Tile } from "../api/client";
import { buildingText, focus, labelledFocus, NO_CLUSTERS, reclustered, step, type ClusterState } from "./clusterState";
import { showing } from "./shownState";

const tile = (k: number): Tile => ({ key: `t${k}`, gif_url: `/g/${k}.gif`, png_url: `/p/${k}.png` }) as Tile;
const four: ClusterState = showing(NO_CLUSTERS, 0, [0, 1, 2, 3].map(tile), new Map([[2, "Snake"]]));

describe("cluster focus", () => {
  it("moves one representative at a time and stops at the ends", () => {
    expect(step(four, 1).index).toBe(1);
    expect(step(four, -1)).toBe(four);
    expect(step(focus(four, 3), 1).index).toBe(3);
    expect(focus(four, 9).index).toBe(3);
  });

  it("after a label, focuses the next representative without one", () => {
    const after = labelledFocus(four, "Aggregation");
    expect(after.saved.get(0)).toBe("Aggregation");
    expect(after.index).toBe(1);
    const last = labelledFocus({ ...after, index: 1 }, "Dispersal");
    expect(last.index).toBe(3); // 2 is labelled already
    expect(four.saved.has(0)).toBe(false); // the old state is untouched
  });

  it("stays on the last open one when none is left after it", () => {
    const st = { ...four, index: 3 };
    expect(labelledFocus(st, "Ring").index).toBe(3);
  });

  it("starts from the first representative after a re-cluster", () => {
    const st = reclustered();
    expect(st.index).toBe(0);
    expect(st.tiles).toEqual([]);
    expect(st.started).toBe(false); // its first GIFs load before it is shown
  });
});

describe("buildingText", () => {
  const params = { samples: 40, k: 4, clustering: "kmedoids" };
  const progress = { generations_done: 0, generations_total: 4, simulations_done: 10, phase: "simulating" as const, queue_position: null };
  it("says how far the archive is simulated", () => {
    expect(buildingText({ params, progress })).toBe("Simulating the archive: 10 of 40 swarms");
  });
  it("says where a queued archive waits (the pushed queue_position)", () => {
    expect(buildingText({ params, progress: { ...progress, phase: "queued", queue_position: 2 } })).toBe("Queued behind 2 other searches; the archive starts after them");
  });
  it("names the clustering", () => {
    expect(buildingText({ params, progress: { ...progress, phase: "clustering" } })).toBe("Clustering 40 behaviours into k = 4 with kmedoids…");
  });
});
