// Links that open a run in the playground as it was: model, genome, seed, agents, steps.
// The same format as the backend's swarmatlas/share/links.py (the report's links):
//   /playground?model=paper&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24&seed=0&agents=24&steps=1200
// Velocities are their shortest round-trip decimal, eta k/24 when that is exactly its value, so
// reading a link gives back the very same numbers. A malformed link is read as far as it is
// valid: each bad parameter is named (with what is allowed) and replaced by its default.
// Another capability model's link names it (model=three-types): its genome is read by that
// model's layout (a genome of another model is a problem, never guessed) and its N is the model's.

import type { ModelsPublic } from "../api/models";
import { EXAMPLE_GENOME, exampleGenome, GenomeParseError, geneKind, isPaperLayout, PAPER_LAYOUT, parseGenome, type GenomeLayout } from "./genome";
import { compactJson, definitionLayout, ModelDefinitionError, parseDefinition } from "./modelDefinition";
import { layoutOf, PAPER } from "./models";

/** The model a link names and its genome's layout. */
export interface LinkModel {
  name: string;
  layout: GenomeLayout;
  /** A user's model (no preset): its JSON, which the link and the requests carry. */
  definition?: Record<string, unknown>;
}

export const PAPER_LINK_MODEL: LinkModel = { name: PAPER, layout: PAPER_LAYOUT };

export interface RunLink {
  /** The model's name ("paper" unless the link names another). */
  model: string;
  genome: number[];
  seed: number;
  agents: number;
  steps: number;
  /** A label to show (the discovery's); "" for none. */
  name: string;
  /** The model's layout (the paper's when absent), to write the genome's fractions. */
  layout?: GenomeLayout;
  /** A user's model: its JSON (the link's ``model`` is then its compact JSON). */
  definition?: Record<string, unknown>;
}

/** What a link's numbers may be ([min, max], the server's limits) and their defaults. */
export interface LinkRules {
  seed: readonly number[];
  agents: readonly number[];
  steps: readonly number[];
  defaults: { agents: number; steps: number };
}

export type LinkParam = "model" | "genome" | "seed" | "agents" | "steps";

export interface LinkProblem {
  param: LinkParam;
  /** A sentence naming the parameter, what is allowed, what the link had and what is shown. */
  message: string;
}

function linkNumber(v: number): string {
  return String(v); // JavaScript's shortest round-trip decimal, as Python's repr
}

/** The ``genome`` value of a link: exact (parsing it gives the same numbers). The paper's eta
 *  is k/24 when exact; another model's type fractions k/N. */
export function linkGenome(genome: readonly number[], layout: GenomeLayout = PAPER_LAYOUT): string {
  const n = isPaperLayout(layout) && layout === PAPER_LAYOUT ? 24 : layout.nAgents;
  return genome
    .map((g, i) => {
      if (geneKind(layout, i).kind !== "split") return linkNumber(g);
      const k = Math.round(g * n);
      return k / n === g ? `${k}/${n}` : linkNumber(g);
    })
    .join(",");
}

/** Percent-encoding that leaves "," and "/" (allowed in a query) readable. */
function encode(value: string): string {
  return encodeURIComponent(value).replace(/%2C/gi, ",").replace(/%2F/gi, "/");
}

/** The query string of a link (without "?"). */
export function linkQuery(link: RunLink): string {
  const pairs: [string, string][] = [
    ["model", link.definition ? compactJson(link.definition) : link.model],
    ["genome", linkGenome(link.genome, link.layout ?? PAPER_LAYOUT)],
    ["seed", String(link.seed)],
    ["agents", String(link.agents)],
    ["steps", String(link.steps)],
  ];
  if (link.name) pairs.push(["name", link.name]);
  return pairs.map(([k, v]) => `${k}=${encode(v)}`).join("&");
}

/** The app path of a link; ``linkUrl`` the full address on ``origin``. */
export function linkPath(link: RunLink): string {
  return `/playground?${linkQuery(link)}`;
}

export function linkUrl(origin: string, link: RunLink): string {
  return `${origin.replace(/\/+$/, "")}${linkPath(link)}`;
}

function readInt(query: Record<string, string>, param: "seed" | "agents" | "steps", range: readonly number[], fallback: number, problems: LinkProblem[]): number {
  const text = query[param];
  if (text === undefined || text === "") return fallback;
  const value = /^\d+$/.test(text) ? Number(text) : NaN;
  if (Number.isSafeInteger(value) && value >= range[0] && value <= range[1]) return value;
  problems.push({ param, message: `The link's ${param} must be an integer in [${range[0]}, ${range[1]}], got "${text}"; showing ${param} ${fallback}.` });
  return fallback;
}

function readGenome(text: string | undefined, model: LinkModel, problems: LinkProblem[]): number[] {
  const example = model.name === PAPER ? [...EXAMPLE_GENOME] : exampleGenome(model.layout);
  if (text === undefined || text === "") return example;
  try {
    return parseGenome(text, model.layout);
  } catch (e) {
    const why = e instanceof GenomeParseError ? e.message : String(e);
    const what = model.name === PAPER ? " (9 numbers: 8 wheel velocities in [-1, 1], then eta in (0, 1), e.g. 0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24)" : ` for the model ${model.name}`;
    problems.push({ param: "genome", message: `The link's genome is not valid${what}: ${why}; showing the example genome.` });
    return example;
  }
}

/** The model a link names, from the server's list (without one, only the paper's is known). */
function readModel(asked: string | undefined, models: ModelsPublic | null, problems: LinkProblem[]): LinkModel {
  if (asked === undefined || asked === "" || asked === PAPER) return PAPER_LINK_MODEL;
  try {
    const definition = parseDefinition(asked);
    if (definition) return { name: typeof definition.name === "string" ? definition.name : "custom", layout: definitionLayout(definition), definition };
  } catch (e) {
    if (!(e instanceof ModelDefinitionError)) throw e;
    problems.push({ param: "model", message: `The link's model is not a capability model's JSON: ${e.message}; showing model paper.` });
    return PAPER_LINK_MODEL;
  }
  const known = models?.models.find((m) => m.name === asked);
  if (known) return { name: known.name, layout: layoutOf(known) };
  const names = models?.models.length ? models.models.map((m) => m.name) : [PAPER];
  problems.push({ param: "model", message: `The link's model must be one of: ${names.join(", ")} (paper: the paper's two-type swarm), got "${asked}"; showing model paper.` });
  return PAPER_LINK_MODEL;
}

/** Another model's N is its own: a link's agents must be it (or left out). */
function readModelAgents(query: Record<string, string>, model: LinkModel, problems: LinkProblem[]): number {
  const n = model.layout.nAgents;
  const text = query.agents;
  if (text !== undefined && text !== "" && text !== String(n)) problems.push({ param: "agents", message: `The link's agents is set by the model ${model.name} (N = ${n}), got "${text}"; showing agents ${n}.` });
  return n;
}

/** A link's query read into a valid run; every bad parameter is a problem and its default.
 *  ``models``: the server's (GET /api/models); null while unknown, when only the paper's is. */
export function readLink(query: Record<string, string>, rules: LinkRules, models: ModelsPublic | null = null): { link: RunLink; problems: LinkProblem[] } {
  const problems: LinkProblem[] = [];
  const model = readModel(query.model, models, problems);
  const genome = readGenome(query.genome, model, problems);
  const seed = readInt(query, "seed", rules.seed, 0, problems);
  const agents = model.name === PAPER ? readInt(query, "agents", rules.agents, rules.defaults.agents, problems) : readModelAgents(query, model, problems);
  const steps = readInt(query, "steps", rules.steps, rules.defaults.steps, problems);
  const link: RunLink = { model: model.name, genome, seed, agents, steps, name: query.name ?? "" };
  if (model.name !== PAPER) link.layout = model.layout;
  if (model.definition) link.definition = model.definition;
  return { link, problems };
}

/** The run of a form's values, or null while one of them is not valid (mid-edit). */
export function formLink(genome: readonly number[], seed: string, agents: string, steps: string, name: string, rules: LinkRules, model: LinkModel = PAPER_LINK_MODEL): RunLink | null {
  const problems: LinkProblem[] = [];
  const query = { seed, agents, steps };
  const values = (["seed", "agents", "steps"] as const).map((p) => readInt(query, p, rules[p], -1, problems));
  if (problems.length || values.some((v) => v < 0) || genome.length !== model.layout.names.length) return null;
  const link: RunLink = { model: model.name, genome: [...genome], seed: values[0], agents: values[1], steps: values[2], name };
  if (model.name !== PAPER) link.layout = model.layout;
  if (model.definition) link.definition = model.definition;
  return link;
}
