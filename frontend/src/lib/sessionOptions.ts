// The options of each discovery mode and the request body they make. Engine names, limits
// and each option's default (the paper's) come from the server (GET /api/options): none of
// them is written here.

import type { OptionsPublic, Schemas, SessionCreate } from "../api/client";
import type { SessionMode } from "./router";

export type FieldKind = "int" | "select" | "bool";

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
  default: number | string | boolean;
  min?: number;
  max?: number;
  choices?: readonly Choice[];
  help?: string;
  /** Shown under "More options" (swarm size and run length). */
  advanced?: boolean;
}

/** What GET /api/options answers. */
export type ServerOptions = OptionsPublic;

// Friendlier names for the engines this app knows; any other registered name shows as itself.
const REPRESENTATION_LABELS: Record<string, string> = {
  "handcrafted-aware": "Handcrafted, type-aware (15 features)",
  handcrafted: "Handcrafted, type-agnostic (5 features)",
  learned: "Learned embedding (5-d)",
  "learned-aware": "Learned embedding, type-aware (15-d)",
  resnet: "ResNet18 features (512-d)",
  "resnet-aware": "ResNet18 features, colour capture (512-d)",
  ssl: "Self-supervised embedding of motion (32-d)",
  "ssl-aware": "Self-supervised embedding of motion, type-aware (32-d)",
};
const CLUSTERING_LABELS: Record<string, string> = {
  kmedoids: "k-medoids",
  hierarchical: "Ward hierarchical",
  spectral: "Spectral",
  "kmedoids-exact": "k-medoids, exact (at most ~20,000)",
  "kmedoids-clara": "k-medoids on samples (CLARA)",
  "hierarchical-exact": "Ward, exact (at most ~20,000)",
  "hierarchical-knn": "Ward on a nearest-neighbour graph",
  "spectral-exact": "Spectral, exact",
  "spectral-lanczos": "Spectral, sparse (Lanczos)",
};
const SOURCE_LABELS: Record<string, string> = { novelty: "Novelty search archive", random: "Uniform random archive" };

function representationLabel(r: ServerOptions["representations"][number]): string {
  const base = REPRESENTATION_LABELS[r.name] ?? (r.dim ? `${r.name} (${r.dim}-d${r.type_aware ? ", type-aware" : ""})` : r.name);
  const q = r.quality ? ` — names the paper's behaviours ${Math.round(r.quality.nn1_accuracy * 100)} % right` : "";
  return r.available ? `${base}${q}` : `${base} — not available here`;
}

function named(values: readonly string[], labels: Record<string, string>): Choice[] {
  return values.map((value) => ({ value, label: labels[value] ?? value }));
}

/** The default of one option of a mode, as the server gives it. */
function serverDefault(options: ServerOptions, mode: SessionMode, name: string): number | string | boolean {
  const value = options.defaults[mode]?.[name];
  if (typeof value === "number" || typeof value === "string" || typeof value === "boolean") return value;
  throw new Error(`the server gave no default for ${mode} option ${name}`);
}

const SHOW_LABELS: Record<string, string> = { "most-novel": "The 3 most novel (the paper's)", "new-to-you": "Novel and new to you" };
const SUGGESTION_LABELS: Record<string, string> = { prior: "From my labels, the paper's gallery until then", own: "From my labels only", off: "None" };

/** The start form's fields of every mode with the server's defaults, choices and limits. */
export function modeFields(options: ServerOptions): Record<SessionMode, FieldSpec[]> {
  const L = options.limits;
  const range = (k: "population" | "generations" | "steps" | "agents" | "k" | "samples" | "seed") => ({ min: L[k][0], max: L[k][1] });
  const reps: Choice[] = options.representations.map((r) => ({ value: r.name, label: representationLabel(r), disabled: !r.available, reason: r.reason ?? undefined }));
  const def = (mode: SessionMode, name: string) => serverDefault(options, mode, name);
  const seed = (m: SessionMode): FieldSpec => ({ name: "seed", label: "Seed", kind: "int", default: def(m, "seed"), ...range("seed"), help: "same seed, same session" });
  const agents = (m: SessionMode): FieldSpec => ({ name: "n_agents", label: "Agents", kind: "int", default: def(m, "n_agents"), ...range("agents"), advanced: true });
  const steps = (m: SessionMode): FieldSpec => ({ name: "steps", label: "Steps per run", kind: "int", default: def(m, "steps"), ...range("steps"), advanced: true });
  const representation = (m: SessionMode): FieldSpec => ({ name: "representation", label: "Representation", kind: "select", default: def(m, "representation"), choices: reps });
  const population = (m: SessionMode, advanced?: boolean): FieldSpec => ({ name: "population", label: "Population", kind: "int", default: def(m, "population"), ...range("population"), advanced });
  const suggestions = (m: SessionMode): FieldSpec => ({ name: "suggestions", label: "Label suggestions", kind: "select", default: def(m, "suggestions"), choices: named(options.suggestion_modes, SUGGESTION_LABELS), advanced: true });
  const learn = (m: SessionMode, help: string): FieldSpec => ({ name: "learn_from_labels", label: "Learn from my labels", kind: "bool", default: def(m, "learn_from_labels"), help, advanced: true });
  return {
    "hil-ns": [
      seed("hil-ns"),
      representation("hil-ns"),
      population("hil-ns"),
      { name: "generations", label: "Generations", kind: "int", default: def("hil-ns", "generations"), ...range("generations") },
      { name: "show", label: "Show", kind: "select", default: def("hil-ns", "show"), choices: named(options.shows, SHOW_LABELS), advanced: true },
      learn("hil-ns", 'novelty in a metric learned from your labels; hides what looks like your "Random" ones'),
      suggestions("hil-ns"),
      agents("hil-ns"),
      steps("hil-ns"),
    ],
    "swarm-chemistry": [seed("swarm-chemistry"), suggestions("swarm-chemistry"), agents("swarm-chemistry"), steps("swarm-chemistry")],
    "hil-rand": [seed("hil-rand"), { name: "samples", label: "Swarms", kind: "int", default: def("hil-rand", "samples"), ...range("samples") }, suggestions("hil-rand"), agents("hil-rand"), steps("hil-rand")],
    automated: [
      seed("automated"),
      { name: "source", label: "Archive", kind: "select", default: def("automated", "source"), choices: named(options.sources, SOURCE_LABELS) },
      representation("automated"),
      { name: "clustering", label: "Clustering", kind: "select", default: def("automated", "clustering"), choices: named(options.clustering_methods, CLUSTERING_LABELS) },
      { name: "k", label: "Clusters (k)", kind: "int", default: def("automated", "k"), ...range("k") },
      { name: "samples", label: "Archive size", kind: "int", default: def("automated", "samples"), ...range("samples") },
      population("automated", true),
      learn("automated", "lets you re-cluster the archive in a metric learned from your labels"),
      suggestions("automated"),
      agents("automated"),
      steps("automated"),
    ],
    guided: [
      seed("guided"),
      representation("guided"),
      { name: "rounds", label: "Rounds", kind: "int", default: def("guided", "rounds"), min: 1, max: 500 },
      { name: "pool_size", label: "Swarms explored", kind: "int", default: def("guided", "pool_size"), min: 100, max: 100000, advanced: true },
      suggestions("guided"),
      agents("guided"),
      steps("guided"),
    ],
  };
}

export class OptionError extends Error {}

/** Check one field's text; returns the typed value or throws OptionError naming the field. */
export function readField(spec: FieldSpec, raw: string): number | string | boolean {
  const text = raw.trim();
  if (spec.kind === "bool") {
    if (text !== "yes" && text !== "no") throw new OptionError(`${spec.label} must be yes or no, got "${text}"`);
    return text === "yes";
  }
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

type Values = Record<string, number | string | boolean>;

function flag(values: Values, name: string): boolean {
  const v = values[name];
  if (typeof v !== "boolean") throw new OptionError(`${name} must be yes or no`);
  return v;
}

function num(values: Values, name: string): number {
  const v = values[name];
  if (typeof v !== "number") throw new OptionError(`${name} must be a number`);
  return v;
}

type Representation = NonNullable<Schemas["HilNsCreate"]["representation"]>;
type Clustering = NonNullable<Schemas["AutomatedCreate"]["clustering"]>;
type Source = NonNullable<Schemas["AutomatedCreate"]["source"]>;
type Show = NonNullable<Schemas["HilNsCreate"]["show"]>;
type Suggestions = NonNullable<Schemas["HilNsCreate"]["suggestions"]>;

function isShow(fields: readonly FieldSpec[], v: number | string | boolean | undefined): v is Show {
  return offered(fields, "show", v);
}

function isSuggestions(fields: readonly FieldSpec[], v: number | string | boolean | undefined): v is Suggestions {
  return offered(fields, "suggestions", v);
}

/** A select's value is one of the choices the server offered (checked, not assumed). */
function offered(fields: readonly FieldSpec[], name: string, value: number | string | boolean | undefined): value is string {
  const spec = fields.find((f) => f.name === name);
  return typeof value === "string" && (spec?.choices ?? []).some((c) => c.value === value && !c.disabled);
}

function isRepresentation(fields: readonly FieldSpec[], v: number | string | boolean | undefined): v is Representation {
  return offered(fields, "representation", v);
}

function isClustering(fields: readonly FieldSpec[], v: number | string | boolean | undefined): v is Clustering {
  return offered(fields, "clustering", v);
}

function isSource(fields: readonly FieldSpec[], v: number | string | boolean | undefined): v is Source {
  return offered(fields, "source", v);
}

function choice<T extends string>(name: string, v: number | string | boolean | undefined, ok: (v: number | string | boolean | undefined) => v is T): T {
  if (ok(v)) return v;
  throw new OptionError(`${name} must be one of the choices the server offers, got "${v}"`);
}

/** The POST /api/sessions body for a mode from the form's text values (unset: the default). */
export function sessionBody(mode: SessionMode, values: Record<string, string>, taxonomyId: number | null, fields: readonly FieldSpec[]): SessionCreate {
  const v: Values = {};
  for (const spec of fields) {
    const raw = values[spec.name];
    v[spec.name] = raw === undefined || raw === "" ? spec.default : readField(spec, raw);
  }
  const common = {
    seed: num(v, "seed"),
    n_agents: num(v, "n_agents"),
    steps: num(v, "steps"),
    suggestions: choice("suggestions", v.suggestions, (x) => isSuggestions(fields, x)),
    ...(taxonomyId === null ? {} : { taxonomy_id: taxonomyId }),
  };
  switch (mode) {
    case "hil-ns":
      return {
        mode,
        ...common,
        representation: choice("representation", v.representation, (x) => isRepresentation(fields, x)),
        population: num(v, "population"),
        generations: num(v, "generations"),
        show: choice("show", v.show, (x) => isShow(fields, x)),
        learn_from_labels: flag(v, "learn_from_labels"),
      };
    case "swarm-chemistry":
      return { mode, ...common };
    case "hil-rand":
      return { mode, ...common, samples: num(v, "samples") };
    case "automated": {
      const k = num(v, "k");
      const samples = num(v, "samples");
      if (k > samples) throw new OptionError(`Clusters (k) = ${k} must not exceed the archive size ${samples}`);
      return {
        mode,
        ...common,
        source: choice("source", v.source, (x) => isSource(fields, x)),
        representation: choice("representation", v.representation, (x) => isRepresentation(fields, x)),
        clustering: choice("clustering", v.clustering, (x) => isClustering(fields, x)),
        k,
        samples,
        population: num(v, "population"),
        learn_from_labels: flag(v, "learn_from_labels"),
      };
    }
    case "guided":
      return {
        mode,
        ...common,
        representation: choice("representation", v.representation, (x) => isRepresentation(fields, x)),
        rounds: num(v, "rounds"),
        pool_size: num(v, "pool_size"),
      };
  }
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
