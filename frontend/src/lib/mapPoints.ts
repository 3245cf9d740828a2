// Behaviour-map points from a session's archive: one per entry, grouped by generation (HIL-NS)
// or cluster (automated), the session's saved discoveries marked.

import { formatNumber } from "./format";

export interface MapPoint {
  /** The behaviour vector projected (PCA) onto the map. */
  vector: number[];
  group: number;
  saved: boolean;
  title: string;
  genome: number[];
  seed: number;
  gifUrl?: string;
}

export interface EntryLike {
  generation: number;
  genome: number[];
  seed: number;
  vector: number[];
  novelty: number | null;
  cluster: number | null;
  gif_url?: string | null;
}

export interface SavedLike {
  genome: number[];
  seed: number;
  label: string;
}

export type ColourBy = "generation" | "cluster";

/** The identity of a run: seed and genome (6 decimals, as the genes are stored). */
export function runKey(seed: number, genome: readonly number[]): string {
  return `${seed}:${genome.map((g) => g.toFixed(6)).join(",")}`;
}

/** One point per archive entry; ``saved`` are this session's discoveries (ringed, labelled). */
export function archivePoints(entries: readonly EntryLike[], saved: readonly SavedLike[], by: ColourBy): MapPoint[] {
  const labels = new Map<string, string>();
  for (const d of saved) labels.set(runKey(d.seed, d.genome), d.label);
  return entries.map((e) => {
    const group = by === "cluster" ? (e.cluster ?? 0) : e.generation;
    const label = labels.get(runKey(e.seed, e.genome));
    const parts = [by === "cluster" ? (e.cluster === null ? "not clustered yet" : `cluster ${e.cluster + 1}`) : `generation ${e.generation + 1}`];
    if (e.novelty !== null) parts.push(`novelty ${formatNumber(e.novelty)}`);
    if (label !== undefined) parts.push(`saved as “${label || "unlabelled"}”`);
    return {
      vector: e.vector,
      group,
      saved: label !== undefined,
      title: parts.join(" · "),
      genome: e.genome,
      seed: e.seed,
      gifUrl: e.gif_url ?? undefined,
    };
  });
}
