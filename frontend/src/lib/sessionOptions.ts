// The options of each discovery mode and the request body they make. Which fields a mode has,
// their types, limits, defaults, choices and descriptions come from its create-request schema
// in the OpenAPI document; the server (GET /api/options) refines what it runs here: its
// registered engines (unavailable ones disabled), its limits and defaults. None is written here.

import type { Api, SessionCreate } from "../api/client";
import { nonNull, SESSION_CREATE_SCHEMAS, type CreateSchema, type PropertySchema } from "../api/sessionSchemas";
import { SESSION_MODES, type SessionMode } from "./router";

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
  /** A yes/no option shown as a checkbox (checked sends "yes"; unchecked leaves the default). */
  checkbox?: boolean;
}

/** What GET /api/options answers (as openapi-fetch reads it: a limit pair is a number[]). */
export type ServerOptions = Awaited<ReturnType<Api["options"]>>;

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

const SHOW_LABELS: Record<string, string> = { "most-novel": "The 3 most novel (the paper's)", "new-to-you": "Novel and new to you" };
const SUGGESTION_LABELS: Record<string, string> = { prior: "From my labels, the paper's gallery until then", own: "From my labels only", off: "None" };
const CHOICE_LABELS: Record<string, Record<string, string>> = { clustering: CLUSTERING_LABELS, source: SOURCE_LABELS, show: SHOW_LABELS, suggestions: SUGGESTION_LABELS };

// How the form presents the schema's fields: their names for people, which are under "More
// options" (in this order), and which are left to the server's default. The fields, their
// types, limits, defaults and choices are the schema's; a field the backend adds shows
// (under its schema title, its description as help) without an edit here.
const LABELS: Record<string, string> = {
  seed: "Seed",
  representation: "Representation",
  population: "Population",
  generations: "Generations",
  show: "Show",
  learn_from_labels: "Learn from my labels",
  suggestions: "Label suggestions",
  n_agents: "Agents",
  steps: "Steps per run",
  source: "Archive",
  clustering: "Clustering",
  k: "Clusters (k)",
  vary_types: "Let types be added or removed",
};
// Guided's own fields keep their schema descriptions as help (they are written for people).
const MODE_LABELS: Partial<Record<SessionMode, Record<string, string>>> = {
  "hil-rand": { samples: "Swarms" },
  automated: { samples: "Archive size" },
  guided: { pool_size: "Swarms to explore", rounds: "Rounds", block: "Exploration block", chooser: "How rounds are chosen", blocks_per_round: "New blocks per round" },
};
const HELP: Record<string, string> = { seed: "same seed, same session" };
const MODE_HELP: Partial<Record<SessionMode, Record<string, string>>> = {
  "hil-ns": { learn_from_labels: 'novelty in a metric learned from your labels; hides what looks like your "Random" ones' },
  automated: { learn_from_labels: "lets you re-cluster the archive in a metric learned from your labels" },
  "swarm-chemistry": { vary_types: "an Advance may give its generation one type more or one fewer (1 in 10 each), as Swarm Chemistry's recipes gain and lose species" },
};
/** Yes/no options shown as a checkbox. */
const CHECKBOXES = new Set(["vary_types"]);
/** Known fields with no help of their own (their schema description is for API users). */
const KNOWN = new Set([...Object.keys(LABELS), "samples"]);
const ADVANCED = ["show", "learn_from_labels", "suggestions", "n_agents", "steps"];
const MODE_ADVANCED: Partial<Record<SessionMode, string[]>> = { automated: ["population"], guided: ["block", "chooser", "blocks_per_round"] };
/** Set elsewhere (mode, the taxonomy chooser) or left to the server's default (Guided's
 *  ``tiles``: its screen is a grid of 8 driven by the keys 1-8); ``model`` is the model picker's
 *  (ui/modelPicker.ts). */
const HIDDEN = new Set(["mode", "taxonomy_id", "novelty_k", "top", "page_size", "lookahead", "tiles", "model"]);
/** Server limits (GET /api/options) by field name, where the limit's key differs. */
const LIMIT_KEYS: Record<string, string> = { n_agents: "agents" };

/** The create-request schema of ``mode``; an error when the OpenAPI document has none. */
function createSchema(mode: SessionMode, schemas: Readonly<Record<string, CreateSchema>>): CreateSchema {
  const schema = schemas[mode];
  if (!schema) throw new Error(`the OpenAPI document has no create-request schema for mode ${mode}`);
  return schema;
}

/** What this server runs of a registry the schema only names (engines can be unavailable). */
function serverChoices(options: ServerOptions, name: string): Choice[] | null {
  if (name === "representation") return options.representations.map((r) => ({ value: r.name, label: representationLabel(r), disabled: !r.available, reason: r.reason ?? undefined }));
  if (name === "clustering") return named(options.clustering_methods, CLUSTERING_LABELS);
  return null;
}

/** One field of a mode's start form from its schema property, refined by this server's options. */
function fieldSpec(options: ServerOptions, mode: SessionMode, name: string, property: PropertySchema): FieldSpec {
  const p = nonNull(property);
  const kind: FieldKind = p.enum ? "select" : p.type === "boolean" ? "bool" : "int";
  const serverDefault = options.defaults[mode]?.[name];
  const def = serverDefault ?? p.default;
  if (typeof def !== "number" && typeof def !== "string" && typeof def !== "boolean") throw new Error(`neither the server nor the schema gives a default for ${mode} option ${name}`);
  const limit = Reflect.get(options.limits, LIMIT_KEYS[name] ?? name);
  const [min, max] = Array.isArray(limit) && limit.length === 2 ? limit : [p.minimum, p.maximum];
  const help = MODE_HELP[mode]?.[name] ?? HELP[name] ?? (KNOWN.has(name) ? undefined : p.description);
  const spec: FieldSpec = { name, label: MODE_LABELS[mode]?.[name] ?? LABELS[name] ?? p.title ?? name, kind, default: def, help, advanced: ADVANCED.includes(name) || MODE_ADVANCED[mode]?.includes(name) };
  if (kind === "int") return { ...spec, min, max };
  if (kind === "select") return { ...spec, choices: serverChoices(options, name) ?? named(p.enum ?? [], CHOICE_LABELS[name] ?? {}) };
  return CHECKBOXES.has(name) ? { ...spec, checkbox: true } : spec;
}

/** A mode's start-form fields: the schema's properties (hidden ones left out), the main ones
 *  first, then those under "More options" in ADVANCED's order. */
export function fieldsOf(options: ServerOptions, mode: SessionMode, schemas: Readonly<Record<string, CreateSchema>> = SESSION_CREATE_SCHEMAS): FieldSpec[] {
  const props = Object.entries(createSchema(mode, schemas).properties).filter(([name]) => !HIDDEN.has(name));
  const fields = props.map(([name, p]) => fieldSpec(options, mode, name, p));
  const rank = (f: FieldSpec) => (f.advanced ? 1 + [...(MODE_ADVANCED[mode] ?? []), ...ADVANCED].indexOf(f.name) : 0);
  return fields.map((f, i) => ({ f, i })).sort((a, b) => rank(a.f) - rank(b.f) || a.i - b.i).map(({ f }) => f);
}

/** The start form's fields of every mode with the server's defaults, choices and limits. */
export function modeFields(options: ServerOptions): Record<SessionMode, FieldSpec[]> {
  return Object.fromEntries(SESSION_MODES.map((m) => [m, fieldsOf(options, m)])) as Record<SessionMode, FieldSpec[]>;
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

/** The POST /api/sessions body for a mode from the form's text values (unset: the default).
 *  Every value is checked against the field specs, which come from the same schema the
 *  SessionCreate type is generated from. */
export function sessionBody(mode: SessionMode, values: Record<string, string>, taxonomyId: number | null, fields: readonly FieldSpec[]): SessionCreate {
  const body: Record<string, number | string | boolean> = { mode };
  for (const spec of fields) {
    const raw = values[spec.name];
    const unset = raw === undefined || raw === "";
    // a default choice is checked too: the server may not run it
    body[spec.name] = unset && spec.kind !== "select" ? spec.default : readField(spec, unset ? String(spec.default) : raw);
  }
  const { k, samples } = body;
  if (typeof k === "number" && typeof samples === "number" && k > samples) throw new OptionError(`Clusters (k) = ${k} must not exceed the archive size ${samples}`);
  if (taxonomyId !== null) body.taxonomy_id = taxonomyId;
  return body as SessionCreate;
}

/** A one-line summary of a session's options, e.g. "population 100 · 50 generations". */
export function paramSummary(mode: string, params: Record<string, unknown>): string {
  const parts: string[] = [];
  const p = params as Record<string, number | string | undefined>;
  const model = params.model;
  if (model !== undefined && model !== null && model !== "paper") parts.push(typeof model === "string" ? `model ${model}` : "a model of its own");
  if (mode === "hil-ns") parts.push(`population ${p.population}`, `${p.generations} generations`, String(p.representation));
  if (mode === "hil-rand") parts.push(`${p.samples} swarms`);
  if (mode === "automated") parts.push(`${p.source} archive of ${p.samples}`, `${p.clustering}, k = ${p.k}`);
  if (mode === "guided") parts.push(`${p.pool_size} explored`, `${p.rounds} rounds`, String(p.representation));
  if (mode === "swarm-chemistry" && params.vary_types === true) parts.push("types vary");
  if (p.n_agents !== undefined && p.n_agents !== 24) parts.push(`${p.n_agents} agents`);
  if (p.steps !== undefined && p.steps !== 1200) parts.push(`${p.steps} steps`);
  return parts.join(" · ");
}
