// A user's capability model given as JSON (``model.to_json()``), as a link or a discovery
// carries it: its genome layout and its legend, read in the browser the way the backend reads
// them (docs/capability-models.md), so a model that is no preset still opens in the playground.
// The server checks the model itself when it runs it (422 naming the field).

import type { ModelSummary } from "../api/models";
import { GENE_NAMES, type GenomeLayout } from "./genome";

/** The 21 wheel speeds -1.0, -0.9, ..., 1.0 (a model's default ``wheel_values``). */
const PAPER_WHEEL = [-1, 1];
/** Okabe & Ito's colour-blind-safe colours (capability/resolve.OKABE_ITO). */
const OKABE_ITO = ["#d55e00", "#0072b2", "#009e73", "#cc79a7"];
const LETTERS = "ABCD";

export class ModelDefinitionError extends Error {}

const whole = (v: unknown, lo: number, hi: number): v is number => typeof v === "number" && Number.isInteger(v) && v >= lo && v <= hi;

function numbers(v: unknown): number[] | null {
  return Array.isArray(v) && v.length && v.every((x) => typeof x === "number" && Number.isFinite(x)) ? (v as number[]) : null;
}

/** The layout of a model's JSON; a ModelDefinitionError names the key that cannot be read. */
export function definitionLayout(def: Record<string, unknown>): GenomeLayout {
  const m = def.n_types, n = def.n_agents, sensors = def.sensors;
  if (!whole(m, 1, 4)) throw new ModelDefinitionError("n_types must be a whole number from 1 to 4");
  if (!whole(n, Math.max(2, m), 200)) throw new ModelDefinitionError(`n_agents must be a whole number from ${Math.max(2, m)} to 200`);
  if (!Array.isArray(sensors) || sensors.length < 1 || sensors.length > 2) throw new ModelDefinitionError("sensors must list 1 or 2 sensors");
  const angleGenes = def.angle_genes === undefined ? [] : def.angle_genes;
  if (!Array.isArray(angleGenes) || !angleGenes.every((k) => whole(k, 0, sensors.length - 1))) throw new ModelDefinitionError("angle_genes must list sensor indices");
  const wheelValues = def.wheel_values === undefined ? PAPER_WHEEL : numbers(def.wheel_values);
  if (!wheelValues) throw new ModelDefinitionError("wheel_values must be a list of numbers");
  const angles = angleGenes.length ? numbers(def.angle_values) : [];
  if (!angles) throw new ModelDefinitionError("angle_values must be a list of numbers");
  const k = sensors.length;
  const states = 2 ** k;
  const paper = m === 2 && k === 1 && !angleGenes.length;
  const wheel = Array.from({ length: m }, (_, t) => Array.from({ length: states }, (_, s) => [`t${t}_s${s}_left`, `t${t}_s${s}_right`]).flat()).flat();
  const names = paper ? [...GENE_NAMES] : [...wheel, ...Array.from({ length: m - 1 }, (_, t) => `t${t}_fraction`), ...angleGenes.map((s: number) => `sensor${s}_angle`)];
  const sorted = [...wheelValues].sort((a, b) => a - b);
  return { names, nTypes: m, nStates: states, nAgents: n, wheel: [sorted[0], sorted[sorted.length - 1]], angles: [...angles].sort((a, b) => a - b) };
}

/** The legend's data of a model's JSON (not a preset: the Okabe-Ito colours). */
export function definitionSummary(def: Record<string, unknown>, layout: GenomeLayout = definitionLayout(def)): ModelSummary {
  const m = layout.nTypes;
  return {
    name: typeof def.name === "string" ? def.name : "a model of its own",
    preset: false,
    digest: "",
    n_types: m,
    n_agents: layout.nAgents,
    genome_length: layout.names.length,
    n_sensors: Math.log2(layout.nStates),
    type_letters: LETTERS.slice(0, m).split(""),
    type_colours: OKABE_ITO.slice(0, m),
  };
}

/** JSON with its keys sorted and no spaces: the backend's compact form (share/links.py). */
export function compactJson(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(compactJson).join(",")}]`;
  if (value && typeof value === "object") {
    const entries = Object.entries(value as Record<string, unknown>).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));
    return `{${entries.map(([k, v]) => `${JSON.stringify(k)}:${compactJson(v)}`).join(",")}}`;
  }
  return JSON.stringify(value);
}

/** A link's ``model`` value that is a model's JSON (it starts with "{"), read; else null. */
export function parseDefinition(text: string): Record<string, unknown> | null {
  if (!text.trim().startsWith("{")) return null;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    throw new ModelDefinitionError(`the model is not JSON (${(e as Error).message})`);
  }
  if (!value || typeof value !== "object" || Array.isArray(value)) throw new ModelDefinitionError("the model must be a JSON object");
  return value as Record<string, unknown>;
}
