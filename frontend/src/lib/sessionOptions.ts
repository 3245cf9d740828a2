// The options of each discovery mode, with the paper's defaults, and the request body they make.
// Engine names and limits come from the server (GET /api/options); FALLBACK_OPTIONS only when
// that request fails.

import type { SessionMode } from "./router";

export type FieldKind = "int" | "select";

export interface Choice {
  value: string;
  label: string;
  /** Registered on the server but unable to run there (``reason`` says why). */
  disabled?: boolean;
  reason?: string;
}

export interface FieldSpec {
  name: string;
  label: string;
  kind: FieldKind;
  default: number | string;
  min?: number;
  max?: number;
  choices?: readonly Choice[];
  help?: string;
  /** Shown under "More options" (swarm size and run length). */
  advanced?: boolean;
}

/** What GET /api/options answers (the generated OptionsPublic, kept structural here). */
export interface ServerOptions {
  representations: { name: string; available: boolean; reason: string | null; dim: number | null; type_aware: boolean | null }[];
  default_representation: string;
  clustering_methods: string[];
  sources: string[];
  limits: Record<"population" | "generations" | "steps" | "agents" | "k" | "samples" | "seed", [number, number]>;
}

// Friendlier names for the engines this app knows; any other registered name shows as itself.
const REPRESENTATION_LABELS: Record<string, string> = {
  "handcrafted-aware": "Handcrafted, type-aware (15 features)",
  handcrafted: "Handcrafted, type-agnostic (5 features)",
  learned: "Learned embedding (5-d)",
  "learned-aware": "Learned embedding, type-aware (15-d)",
  resnet: "ResNet18 features (512-d)",
  "resnet-aware": "ResNet18 features, colour capture (512-d)",
};
const CLUSTERING_LABELS: Record<string, string> = { kmedoids: "k-medoids", hierarchical: "Ward hierarchical", spectral: "Spectral" };
const SOURCE_LABELS: Record<string, string> = { novelty: "Novelty search archive", random: "Uniform random archive" };

/**
 * The built-in options, used only when GET /api/options fails (an older server): the
 * representations and clustering methods every SwarmAtlas server registers, and its limits.
 */
export const FALLBACK_OPTIONS: ServerOptions = {
  representations: [
    { name: "handcrafted-aware", available: true, reason: null, dim: 15, type_aware: true },
    { name: "handcrafted", available: true, reason: null, dim: 5, type_aware: false },
  ],
  default_representation: "handcrafted-aware",
  clustering_methods: ["kmedoids", "hierarchical", "spectral"],
  sources: ["novelty", "random"],
  limits: { population: [2, 1000], generations: [1, 500], steps: [1, 20000], agents: [2, 200], k: [2, 100], samples: [1, 100000], seed: [0, 2 ** 32 - 1] },
};

function representationLabel(r: ServerOptions["representations"][number]): string {
  const base = REPRESENTATION_LABELS[r.name] ?? (r.dim ? `${r.name} (${r.dim}-d${r.type_aware ? ", type-aware" : ""})` : r.name);
  return r.available ? base : `${base} — not available here`;
}

function named(values: readonly string[], labels: Record<string, string>): Choice[] {
  return values.map((value) => ({ value, label: labels[value] ?? value }));
}

/** The start form's fields of every mode with the paper's defaults and the server's choices. */
export function modeFields(options: ServerOptions = FALLBACK_OPTIONS): Record<SessionMode, FieldSpec[]> {
  const L = options.limits;
  const range = (k: keyof ServerOptions["limits"]) => ({ min: L[k][0], max: L[k][1] });
  const reps: Choice[] = options.representations.map((r) => ({ value: r.name, label: representationLabel(r), disabled: !r.available, reason: r.reason ?? undefined }));
  const seed: FieldSpec = { name: "seed", label: "Seed", kind: "int", default: 0, ...range("seed"), help: "same seed, same session" };
  const agents: FieldSpec = { name: "n_agents", label: "Agents", kind: "int", default: 24, ...range("agents"), advanced: true };
  const steps: FieldSpec = { name: "steps", label: "Steps per run", kind: "int", default: 1200, ...range("steps"), advanced: true };
  const representation: FieldSpec = { name: "representation", label: "Representation", kind: "select", default: options.default_representation, choices: reps };
  const population = (advanced?: boolean): FieldSpec => ({ name: "population", label: "Population", kind: "int", default: 100, ...range("population"), advanced });
  return {
    "hil-ns": [seed, representation, population(), { name: "generations", label: "Generations", kind: "int", default: 50, ...range("generations") }, agents, steps],
    "swarm-chemistry": [seed, agents, steps],
    "hil-rand": [seed, { name: "samples", label: "Swarms", kind: "int", default: 150, ...range("samples") }, agents, steps],
    automated: [
      seed,
      { name: "source", label: "Archive", kind: "select", default: options.sources[0] ?? "novelty", choices: named(options.sources, SOURCE_LABELS) },
      representation,
      { name: "clustering", label: "Clustering", kind: "select", default: options.clustering_methods[0] ?? "kmedoids", choices: named(options.clustering_methods, CLUSTERING_LABELS) },
      { name: "k", label: "Clusters (k)", kind: "int", default: 20, ...range("k") },
      { name: "samples", label: "Archive size", kind: "int", default: 5000, ...range("samples") },
      population(true),
      agents,
      steps,
    ],
  };
}

/** The paper's defaults: novelty search 100 x 50, HIL-Rand 150, automated k = 20 of 5000. */
export const MODE_FIELDS: Record<SessionMode, FieldSpec[]> = modeFields();

export class OptionError extends Error {}

/** Check one field's text; returns the typed value or throws OptionError naming the field. */
export function readField(spec: FieldSpec, raw: string): number | string {
  const text = raw.trim();
  if (spec.kind === "select") {
    const choice = spec.choices?.find((c) => c.value === text);
    const allowed = (spec.choices ?? []).filter((c) => !c.disabled).map((c) => c.value);
    if (!choice) throw new OptionError(`${spec.label} must be one of ${allowed.join(", ")}, got "${text}"`);
    if (choice.disabled) throw new OptionError(`${spec.label} “${text}” cannot run on this server${choice.reason ? `: ${choice.reason}` : ""}`);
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
  fields: readonly FieldSpec[] = MODE_FIELDS[mode],
): Record<string, unknown> {
  const body: Record<string, unknown> = { mode };
  for (const spec of fields) {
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
