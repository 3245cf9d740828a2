// Links that open a run in the playground as it was: model, genome, seed, agents, steps.
// The same format as the backend's swarmatlas/share/links.py (the report's links):
//   /playground?model=paper&genome=0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24&seed=0&agents=24&steps=1200
// Velocities are their shortest round-trip decimal, eta k/24 when that is exactly its value, so
// reading a link gives back the very same numbers. A malformed link is read as far as it is
// valid: each bad parameter is named (with what is allowed) and replaced by its default.

import { EXAMPLE_GENOME, GenomeParseError, parseGenome, toGenome, type Genome } from "./genome";

/** The models a link may name: the paper's only, until capability models exist. */
export const LINK_MODELS = ["paper"] as const;
export type LinkModel = (typeof LINK_MODELS)[number];

export interface RunLink {
  model: LinkModel;
  genome: Genome;
  seed: number;
  agents: number;
  steps: number;
  /** A label to show (the discovery's); "" for none. */
  name: string;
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

/** The ``genome`` value of a link: exact (parsing it gives the same 9 numbers). */
export function linkGenome(genome: readonly number[]): string {
  const parts = genome.slice(0, 8).map(linkNumber);
  const k = Math.round(genome[8] * 24);
  parts.push(k / 24 === genome[8] ? `${k}/24` : linkNumber(genome[8]));
  return parts.join(",");
}

/** Percent-encoding that leaves "," and "/" (allowed in a query) readable. */
function encode(value: string): string {
  return encodeURIComponent(value).replace(/%2C/gi, ",").replace(/%2F/gi, "/");
}

/** The query string of a link (without "?"). */
export function linkQuery(link: RunLink): string {
  const pairs: [string, string][] = [
    ["model", link.model],
    ["genome", linkGenome(link.genome)],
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

function readGenome(text: string | undefined, problems: LinkProblem[]): Genome {
  if (text === undefined || text === "") return toGenome([...EXAMPLE_GENOME]);
  try {
    return parseGenome(text);
  } catch (e) {
    const why = e instanceof GenomeParseError ? e.message : String(e);
    problems.push({ param: "genome", message: `The link's genome is not valid (9 numbers: 8 wheel velocities in [-1, 1], then eta in (0, 1), e.g. 0.9,1,0.7,0.7,0.9,-0.7,1,0.8,8/24): ${why}; showing the example genome.` });
    return toGenome([...EXAMPLE_GENOME]);
  }
}

/** A link's query read into a valid run; every bad parameter is a problem and its default. */
export function readLink(query: Record<string, string>, rules: LinkRules): { link: RunLink; problems: LinkProblem[] } {
  const problems: LinkProblem[] = [];
  let model: LinkModel = "paper";
  const asked = query.model;
  if (asked !== undefined && asked !== "") {
    const known = LINK_MODELS.find((m) => m === asked);
    if (known) model = known;
    else problems.push({ param: "model", message: `The link's model must be one of: ${LINK_MODELS.join(", ")} (the paper's two-type swarm), got "${asked}"; showing model paper.` });
  }
  const genome = readGenome(query.genome, problems);
  const seed = readInt(query, "seed", rules.seed, 0, problems);
  const agents = readInt(query, "agents", rules.agents, rules.defaults.agents, problems);
  const steps = readInt(query, "steps", rules.steps, rules.defaults.steps, problems);
  return { link: { model, genome, seed, agents, steps, name: query.name ?? "" }, problems };
}

/** The run of a form's values, or null while one of them is not valid (mid-edit). */
export function formLink(genome: readonly number[], seed: string, agents: string, steps: string, name: string, rules: LinkRules): RunLink | null {
  const problems: LinkProblem[] = [];
  const query = { seed, agents, steps };
  const values = (["seed", "agents", "steps"] as const).map((p) => readInt(query, p, rules[p], -1, problems));
  if (problems.length || values.some((v) => v < 0) || genome.length !== 9) return null;
  return { model: "paper", genome: toGenome([...genome]), seed: values[0], agents: values[1], steps: values[2], name };
}
