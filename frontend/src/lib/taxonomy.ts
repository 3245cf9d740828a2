// Grouping discoveries by label and counting discoveries per session, for the Taxonomy screen.

import type { SessionMode } from "./router";

export interface DiscoveryLike {
  id: number;
  label: string;
  session_id: number | null;
  mode: string | null;
}

export interface LabelGroup<D> {
  label: string;
  discoveries: D[];
}

export const UNLABELLED = "(no label)";

/** Discoveries grouped by label, in the taxonomy's label order; empty labels are kept when asked. */
export function groupByLabel<D extends DiscoveryLike>(
  discoveries: readonly D[],
  labels: readonly string[],
  keepEmpty = false,
): LabelGroup<D>[] {
  const byLabel = new Map<string, D[]>();
  for (const d of discoveries) {
    const key = d.label || UNLABELLED;
    if (!byLabel.has(key)) byLabel.set(key, []);
    byLabel.get(key)!.push(d);
  }
  const order = [...labels, ...[...byLabel.keys()].filter((l) => !labels.includes(l) && l !== UNLABELLED).sort()];
  if (byLabel.has(UNLABELLED)) order.push(UNLABELLED);
  return order
    .map((label) => ({ label, discoveries: byLabel.get(label) ?? [] }))
    .filter((g) => keepEmpty || g.discoveries.length > 0);
}

/** The set of labels (lower-cased) that have at least one discovery. */
export function foundLabels(discoveries: readonly DiscoveryLike[]): Set<string> {
  return new Set(discoveries.filter((d) => d.label).map((d) => d.label.toLowerCase()));
}

export interface SessionLike {
  id: number;
  mode: string;
  taxonomy_id: number;
  discovery_count: number;
  seed: number;
}

export interface ModeCounts {
  mode: SessionMode;
  sessions: { id: number; seed: number; count: number }[];
  mean: number;
}

/** Per-mode discovery counts (distinct labels per session) of one taxonomy's sessions. */
export function countsByMode(sessions: readonly SessionLike[], taxonomyId: number, modes: readonly SessionMode[]): ModeCounts[] {
  return modes.map((mode) => {
    const rows = sessions
      .filter((s) => s.mode === mode && s.taxonomy_id === taxonomyId)
      .map((s) => ({ id: s.id, seed: s.seed, count: s.discovery_count }))
      .sort((a, b) => a.id - b.id);
    const mean = rows.length ? rows.reduce((t, r) => t + r.count, 0) / rows.length : 0;
    return { mode, sessions: rows, mean };
  });
}
