// The options of each discovery mode, with the paper's defaults, and the request body they make.

import type { SessionMode } from "./router";

export type FieldKind = "int" | "select";

export interface FieldSpec {
  name: string;
  label: string;
  kind: FieldKind;
  default: number | string;
  min?: number;
  max?: number;
  choices?: readonly { value: string; label: string }[];
  help?: string;
  /** Shown under "More options" (swarm size and run length). */
  advanced?: boolean;
}

// Names the backend registers (swarmatlas.representations / swarmatlas.clustering); there is no
// route listing them yet, so they are mirrored here (see the report's API requests).
export const REPRESENTATIONS = [
  { value: "handcrafted-aware", label: "Handcrafted, type-aware (15 features)" },
  { value: "handcrafted", label: "Handcrafted, type-agnostic (5 features)" },
] as const;
export const CLUSTERINGS = [
  { value: "kmedoids", label: "k-medoids" },
  { value: "hierarchical", label: "Ward hierarchical" },
  { value: "spectral", label: "Spectral" },
] as const;
export const SOURCES = [
  { value: "novelty", label: "Novelty search archive" },
  { value: "random", label: "Uniform random archive" },
] as const;

const SEED: FieldSpec = { name: "seed", label: "Seed", kind: "int", default: 0, min: 0, max: 2 ** 32 - 1, help: "same seed, same session" };
const AGENTS: FieldSpec = { name: "n_agents", label: "Agents", kind: "int", default: 24, min: 2, max: 200, advanced: true };
const STEPS: FieldSpec = { name: "steps", label: "Steps per run", kind: "int", default: 1200, min: 1, max: 20000, advanced: true };
const REPRESENTATION: FieldSpec = { name: "representation", label: "Representation", kind: "select", default: "handcrafted-aware", choices: REPRESENTATIONS };

/** The paper's defaults: novelty search 100 x 50, HIL-Rand 150, automated k = 20 of 5000. */
export const MODE_FIELDS: Record<SessionMode, FieldSpec[]> = {
  "hil-ns": [
    SEED,
    REPRESENTATION,
    { name: "population", label: "Population", kind: "int", default: 100, min: 2, max: 1000 },
    { name: "generations", label: "Generations", kind: "int", default: 50, min: 1, max: 500 },
    AGENTS,
    STEPS,
  ],
  "swarm-chemistry": [SEED, AGENTS, STEPS],
  "hil-rand": [SEED, { name: "samples", label: "Swarms", kind: "int", default: 150, min: 1, max: 100000 }, AGENTS, STEPS],
  automated: [
    SEED,
    { name: "source", label: "Archive", kind: "select", default: "novelty", choices: SOURCES },
    REPRESENTATION,
    { name: "clustering", label: "Clustering", kind: "select", default: "kmedoids", choices: CLUSTERINGS },
    { name: "k", label: "Clusters (k)", kind: "int", default: 20, min: 2, max: 100 },
    { name: "samples", label: "Archive size", kind: "int", default: 5000, min: 1, max: 100000 },
    { name: "population", label: "Population", kind: "int", default: 100, min: 2, max: 1000, advanced: true },
    AGENTS,
    STEPS,
  ],
};

export class OptionError extends Error {}

/** Check one field's text; returns the typed value or throws OptionError naming the field. */
export function readField(spec: FieldSpec, raw: string): number | string {
  const text = raw.trim();
  if (spec.kind === "select") {
    const ok = spec.choices?.some((c) => c.value === text);
    if (!ok) throw new OptionError(`${spec.label} must be one of ${spec.choices?.map((c) => c.value).join(", ")}, got "${text}"`);
    return text;
  }
  if (!/^[-+]?\d+$/.test(text)) throw new OptionError(`${spec.label} must be a whole number, got "${text}"`);
  const n = Number(text);
  if ((spec.min !== undefined && n < spec.min) || (spec.max !== undefined && n > spec.max)) {
    throw new OptionError(`${spec.label} must be between ${spec.min} and ${spec.max}, got ${n}`);
  }
  return n;
}

/** The POST /api/sessions body for a mode from the form's text values. */
export function sessionBody(
  mode: SessionMode,
  values: Record<string, string>,
  taxonomyId: number | null,
): Record<string, unknown> {
  const body: Record<string, unknown> = { mode };
  for (const spec of MODE_FIELDS[mode]) {
    const raw = values[spec.name];
    body[spec.name] = raw === undefined || raw === "" ? spec.default : readField(spec, raw);
  }
  if (mode === "automated" && (body.k as number) > (body.samples as number)) {
    throw new OptionError(`Clusters (k) = ${body.k} must not exceed the archive size ${body.samples}`);
  }
  if (taxonomyId !== null) body.taxonomy_id = taxonomyId;
  return body;
}

/** A one-line summary of a session's options, e.g. "population 100 · 50 generations". */
export function paramSummary(mode: string, params: Record<string, unknown>): string {
  const parts: string[] = [];
  const p = params as Record<string, number | string | undefined>;
  if (mode === "hil-ns") parts.push(`population ${p.population}`, `${p.generations} generations`, String(p.representation));
  if (mode === "hil-rand") parts.push(`${p.samples} swarms`);
  if (mode === "automated") parts.push(`${p.source} archive of ${p.samples}`, `${p.clustering}, k = ${p.k}`);
  if (p.n_agents !== undefined && p.n_agents !== 24) parts.push(`${p.n_agents} agents`);
  if (p.steps !== undefined && p.steps !== 1200) parts.push(`${p.steps} steps`);
  return parts.join(" · ");
}
