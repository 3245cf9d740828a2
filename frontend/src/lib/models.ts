// Capability models in the browser (pure): the paper's model as the default, a model's genome
// layout, the create body with the chosen model, which representations a model can use, and
// the legend's entries. The data is GET /api/models (api/models.ts) and each payload's
// ``model`` summary; a payload without one (saved before capability models) is the paper's.

import type { ModelPublic, ModelSummary, ModelsPublic } from "../api/models";
import { PAPER_LAYOUT, typeCounts, type GenomeLayout } from "./genome";
import type { Choice, FieldSpec } from "./sessionOptions";

export const PAPER = "paper";

/** The paper's model as resolve.model_summary gives it (its red and green). */
export const PAPER_SUMMARY: ModelSummary = {
  name: PAPER,
  preset: true,
  digest: "",
  n_types: 2,
  n_agents: 24,
  genome_length: 9,
  n_sensors: 1,
  type_letters: ["A", "B"],
  type_colours: ["#e22828", "#1eaa46"],
};

function isSummary(v: unknown): v is ModelSummary {
  if (!v || typeof v !== "object") return false;
  const m = v as Partial<ModelSummary>;
  return typeof m.name === "string" && typeof m.n_types === "number" && Array.isArray(m.type_colours) && Array.isArray(m.type_letters);
}

/** The ``model`` summary of a session, tile or discovery payload; the paper's when it has none. */
export function summaryOf(payload: unknown): ModelSummary {
  const m = payload && typeof payload === "object" ? (payload as { model?: unknown }).model : undefined;
  return isSummary(m) ? m : PAPER_SUMMARY;
}

export function isPaper(model: ModelSummary | string | null | undefined): boolean {
  const name = typeof model === "string" ? model : model?.name;
  return name === undefined || name === null || name === PAPER;
}

/** A model's genome layout (names, types, sensor states, N, gene domains). */
export function layoutOf(m: ModelPublic): GenomeLayout {
  if (m.name === PAPER) return PAPER_LAYOUT;
  const angles = [...m.angle_values].sort((a, b) => a - b);
  return { names: m.gene_names, nTypes: m.n_types, nStates: 2 ** m.n_sensors, nAgents: m.n_agents, wheel: m.wheel_range, angles };
}

/** The layout a summary implies, enough to count a genome's agents per type (not to name genes). */
export function summaryLayout(s: ModelSummary): GenomeLayout {
  if (isPaper(s)) return PAPER_LAYOUT;
  return { names: Array.from({ length: s.genome_length }, (_, i) => `g${i}`), nTypes: s.n_types, nStates: 2 ** s.n_sensors, nAgents: s.n_agents, wheel: [-1, 1], angles: [] };
}

/** ``[M]`` agents per type of a run (``nAgents``: the run's N, which the paper's model leaves
 *  open), or null when the genome does not fit the model. */
export function runCounts(genome: readonly number[] | null | undefined, s: ModelSummary, nAgents?: number): number[] | null {
  if (!genome || genome.length !== s.genome_length) return null;
  const n = isPaper(s) ? (nAgents ?? s.n_agents) : s.n_agents;
  return typeCounts(genome, summaryLayout(s), n);
}

/** The model by name in the server's list (null when it is not there). */
export function findModel(models: ModelsPublic | null, name: string): ModelPublic | null {
  return models?.models.find((m) => m.name === name) ?? null;
}

/** The picker's choices: every model the server lists, the default first. */
export function modelChoices(models: ModelsPublic | null): { value: string; label: string }[] {
  if (!models || !models.models.length) return [{ value: PAPER, label: "paper — the paper's two-type swarm of 24" }];
  const ordered = [...models.models].sort((a, b) => Number(b.name === models.default) - Number(a.name === models.default));
  // a title that starts with the model's name says it already ("three-types: 3 types, ...")
  return ordered.map((m) => ({ value: m.name, label: m.title.startsWith(m.name) ? m.title : `${m.name} — ${m.title}` }));
}

/** One line on a model: "3 types · 24 agents · 1 sensor · 14 genes". */
export function modelFacts(s: ModelSummary): string {
  const plural = (n: number, w: string) => `${n} ${w}${n === 1 ? "" : "s"}`;
  return [plural(s.n_types, "type"), `${s.n_agents} agents${isPaper(s) ? " (an option)" : ""}`, plural(s.n_sensors, "sensor"), plural(s.genome_length, "gene")].join(" · ");
}

/** A create (or simulate) body under ``model``: the paper's body is left exactly as it is
 *  (no ``model`` key); any other model (a preset's name or a model's JSON, as a session's params
 *  store it) is named and its N is the model's: ``nAgents`` when known, else left to the server. */
export function withModel<T extends object>(body: T, model: unknown, nAgents?: number): T {
  if (model === undefined || model === null || model === PAPER) return body;
  const out: Record<string, unknown> = { ...body, model };
  if (nAgents === undefined) delete out.n_agents;
  else out.n_agents = nAgents;
  return out as T;
}

/** The start form's fields under ``model``: a representation the model cannot use is disabled
 *  with the model's reason (and is not the default); the agents field goes for a model that
 *  fixes its own N. The paper's model leaves the fields as the server gave them. Swarm Chemistry's
 *  ``vary_types`` is left out under a model whose types cannot vary. */
export function fieldsForModel(fields: readonly FieldSpec[], model: ModelPublic | null): FieldSpec[] {
  fields = fields.filter((f) => f.name !== "vary_types" || typesCanVary(model));
  if (!model || isPaper(model)) return [...fields];
  return fields.filter((f) => f.name !== "n_agents").map((f) => (f.name === "representation" ? representationField(f, model) : f));
}

/** Whether a Swarm Chemistry session under ``model`` may add or remove a type (the server's
 *  search/chemistry_model.types_can_vary): not when a sensor sees one type only (it names a type
 *  index that adding or removing types would change). Unknown (null): the server decides. */
export function typesCanVary(model: ModelPublic | null): boolean {
  const sensors = model ? (model.definition as { sensors?: unknown }).sensors : undefined;
  if (!Array.isArray(sensors)) return true;
  return !sensors.some((s: unknown) => s !== null && typeof s === "object" && (s as { sees?: unknown }).sees != null);
}

function representationField(f: FieldSpec, model: ModelPublic): FieldSpec {
  const use = new Map(model.representations.map((r) => [r.name, r]));
  const choices: Choice[] = (f.choices ?? []).map((c) => {
    const r = use.get(c.value);
    // the type-aware hand-crafted vector is 5 per type and 5 of all: 5 (M + 1) under any model
    if (c.value === "handcrafted-aware") c = { ...c, label: c.label.replace("(15 features)", `(${5 * (model.n_types + 1)} features)`) };
    if (!r || r.available || c.disabled) return c;
    return { ...c, disabled: true, reason: r.reason ?? `not usable with the model ${model.name}`, label: `${c.label} — not for ${model.name}: ${r.reason ?? "not usable"}` };
  });
  const def = choices.find((c) => c.value === f.default && !c.disabled) ?? choices.find((c) => !c.disabled);
  return { ...f, choices, default: def ? def.value : f.default };
}

export interface LegendEntry {
  letter: string;
  colour: string;
  /** Agents of that type in the run, null where not known. */
  count: number | null;
}

/** One entry per type: its letter, its colour and (where known) how many agents it has. */
export function legendEntries(s: ModelSummary, counts?: readonly number[] | null): LegendEntry[] {
  const known = counts && counts.length === s.n_types ? counts : null;
  return s.type_letters.map((letter, t) => ({ letter, colour: s.type_colours[t] ?? "#888888", count: known ? known[t] : null }));
}
