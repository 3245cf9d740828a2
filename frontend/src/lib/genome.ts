// Genomes in the browser: the paper's notation, e.g. [0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24],
// and any capability model's genome through its layout (docs/capability-models.md): for each type
// t and sensor state s the (left, right) wheel speeds, then the fractions of types 0..M-2, then
// the angle genes. The paper's layout (PAPER_LAYOUT, the default everywhere) reads, writes and
// checks exactly as before capability models.

export const GENE_NAMES = [
  "vA_l0", "vA_r0", "vA_l1", "vA_r1", "vB_l0", "vB_r0", "vB_l1", "vB_r1", "eta",
] as const;

const LETTERS = "ABCD";

export class GenomeParseError extends Error {}

/** 9 numbers: the request schemas' genome (a tuple, so its length is part of the type). */
export type Genome = [number, number, number, number, number, number, number, number, number];

/** How a model's genome is laid out: what the editor, the parser and the counts need. */
export interface GenomeLayout {
  /** ``[L]`` the model's gene names (the paper's for the paper's layout). */
  names: readonly string[];
  /** Types M (1 to 4). */
  nTypes: number;
  /** Sensor states S = 2^K (K = 1 or 2 sensors). */
  nStates: number;
  /** The model's N (the paper's model: 24, its slider's scale; its runs may use any N). */
  nAgents: number;
  /** ``[min, max]`` of a wheel speed. */
  wheel: readonly number[];
  /** The values an angle gene may take (sorted); empty without angle genes. */
  angles: readonly number[];
}

export const PAPER_LAYOUT: GenomeLayout = { names: GENE_NAMES, nTypes: 2, nStates: 2, nAgents: 24, wheel: [-1, 1], angles: [] };

export const nWheelGenes = (l: GenomeLayout): number => l.nTypes * l.nStates * 2;
export const nSplitGenes = (l: GenomeLayout): number => l.nTypes - 1;
export const nAngleGenes = (l: GenomeLayout): number => l.names.length - nWheelGenes(l) - nSplitGenes(l);

/** The paper's 9-gene layout (also fov-noisy's and large's: their genes are named as the paper's). */
export function isPaperLayout(l: GenomeLayout): boolean {
  return l.names.length === 9 && l.names.every((n, i) => n === GENE_NAMES[i]);
}

/** What a gene is: a wheel speed, a type's fraction, or a sensor's angle. */
export type GeneKind = { kind: "wheel"; type: number; state: number; side: "left" | "right" } | { kind: "split"; type: number } | { kind: "angle"; sensor: number };

export function geneKind(l: GenomeLayout, i: number): GeneKind {
  const w = nWheelGenes(l);
  if (i < w) return { kind: "wheel", type: Math.floor(i / (l.nStates * 2)), state: Math.floor(i / 2) % l.nStates, side: i % 2 === 0 ? "left" : "right" };
  if (i < w + nSplitGenes(l)) return { kind: "split", type: i - w };
  const m = /^sensor(\d+)_angle$/.exec(l.names[i] ?? "");
  return { kind: "angle", sensor: m ? Number(m[1]) : i - w - nSplitGenes(l) + 1 };
}

/** Nine numbers as a Genome; anything else is a GenomeParseError (no checks of the values). */
export function toGenome(values: readonly number[]): Genome {
  if (values.length !== 9) {
    throw new GenomeParseError(`a genome has exactly 9 genes [${GENE_NAMES.join(", ")}], got ${values.length}`);
  }
  const [a, b, c, d, e, f, g, h, eta] = values;
  return [a, b, c, d, e, f, g, h, eta];
}

function parseNumber(text: string, index: number): number {
  const part = text.trim();
  const m = /^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?:\/\s*(\d+\.?\d*))?$/.exec(part);
  if (!m) throw new GenomeParseError(`gene ${index}: "${part}" is not a number or a fraction a/b`);
  let value = Number(m[1]);
  if (m[2] !== undefined) {
    const den = Number(m[2]);
    if (den === 0) throw new GenomeParseError(`gene ${index}: division by zero in "${part}"`);
    value /= den;
  }
  return value;
}

/** Check ``values`` under ``layout`` with the backend's rules (capability/genes.py), naming the gene. */
export function checkGenome(values: readonly number[], layout: GenomeLayout = PAPER_LAYOUT): number[] {
  const names = layout.names;
  if (values.length !== names.length) throw new GenomeParseError(`a genome has exactly ${names.length} genes [${names.join(", ")}], got ${values.length}`);
  const [lo, hi] = layout.wheel;
  let total = 0;
  values.forEach((v, i) => {
    const g = geneKind(layout, i);
    if (!Number.isFinite(v)) throw new GenomeParseError(`gene ${i} (${names[i]}) must be a finite number, got ${v}`);
    if (g.kind === "wheel" && (v < lo || v > hi)) throw new GenomeParseError(`gene ${i} (${names[i]}) is a wheel velocity in [${lo}, ${hi}], got ${v}`);
    if (g.kind === "split") {
      if (isPaperLayout(layout) && !(v > 0 && v < 1)) throw new GenomeParseError(`gene 8 (eta) is the type-A fraction in (0, 1), got ${v}`);
      if (!(v > 0 && v < 1)) throw new GenomeParseError(`gene ${i} (${names[i]}) is the type-${LETTERS[g.type]} fraction in (0, 1), got ${v}`);
      total += v;
      if (total >= 1) throw new GenomeParseError(`gene ${i} (${names[i]}): the type fractions add up to ${Number(total.toFixed(6))} here; they must add up to less than 1 (type ${LETTERS[layout.nTypes - 1]} takes the rest)`);
    }
    if (g.kind === "angle") {
      const [alo, ahi] = [layout.angles[0], layout.angles[layout.angles.length - 1]];
      if (!(v >= alo && v <= ahi)) throw new GenomeParseError(`gene ${i} (${names[i]}) is sensor ${g.sensor}'s mounting angle in [${alo.toFixed(4)}, ${ahi.toFixed(4)}] radians, got ${v}`);
    }
  });
  return [...values];
}

/** Parse "g0,...,gL-1" or "[..., 8/24]" into the layout's L numbers, with the backend's rules. */
export function parseGenome(text: string): Genome;
export function parseGenome(text: string, layout: GenomeLayout): number[];
export function parseGenome(text: string, layout: GenomeLayout = PAPER_LAYOUT): number[] {
  let body = text.trim();
  if (body.startsWith("[") && body.endsWith("]")) body = body.slice(1, -1);
  const parts = body.includes(",") ? body.split(",") : body.split(/\s+/).filter(Boolean);
  return checkGenome(parts.map((p, i) => parseNumber(p, i)), layout);
}

function velocity(v: number): string {
  return Number.isInteger(v * 10) ? v.toFixed(1) : String(Number(v.toFixed(3)));
}

/** A fraction as k/N when that is exactly its value, else its shortest decimal. */
function fraction(f: number, n: number): string {
  const k = Math.round(f * n);
  return k / n === f ? `${k}/${n}` : String(f);
}

/** The paper's notation: velocities as decimals, fractions as n/N when exact (the paper: n/24). */
export function formatGenome(genome: readonly number[], layout: GenomeLayout = PAPER_LAYOUT): string {
  if (isPaperLayout(layout) && layout.nAgents === 24) {
    const n24 = genome[8] * 24;
    const eta = Math.abs(n24 - Math.round(n24)) < 1e-9 ? `${Math.round(n24)}/24` : String(Number(genome[8].toFixed(4)));
    return `[${[...genome.slice(0, 8).map(velocity), eta].join(", ")}]`;
  }
  const parts = genome.map((g, i) => {
    const kind = geneKind(layout, i).kind;
    return kind === "wheel" ? velocity(g) : kind === "split" ? fraction(g, layout.nAgents) : String(g);
  });
  return `[${parts.join(", ")}]`;
}

/** (n_A, n_B) for a type-A fraction eta and N agents, as the backend computes them. */
export function agentCounts(eta: number, nAgents: number): [number, number] {
  const nA = Math.min(Math.max(Math.round(nAgents * eta), 1), nAgents - 1);
  return [nA, nAgents - nA];
}

/** Python's round(): half to even. */
function roundHalfEven(x: number): number {
  const r = Math.round(x);
  return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

/** ``[M]`` whole counts of a genome's split genes at N agents (capability/genes.counts_batch). */
export function typeCounts(genome: readonly number[], layout: GenomeLayout, nAgents: number = layout.nAgents): number[] {
  const m = layout.nTypes;
  const out: number[] = [];
  let left = nAgents;
  for (let t = 0; t < m - 1; t++) {
    const high = left - (m - 1 - t);
    const n = Math.min(Math.max(roundHalfEven(nAgents * genome[nWheelGenes(layout) + t]), 1), high);
    out.push(n);
    left -= n;
  }
  out.push(left);
  return out;
}

/** A genome as a URL query value (the paper's notation, which parseGenome reads back). */
export function genomeParam(genome: readonly number[], layout: GenomeLayout = PAPER_LAYOUT): string {
  return formatGenome(genome, layout).replace(/\s+/g, "");
}

/** The default playground genome: the paper's Eye behaviour. */
export const EXAMPLE_GENOME: readonly number[] = [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24];

/** A valid example genome of any layout: the paper's Eye for the paper's layout; else each type
 *  driving forward and turning when it sees something, the counts as even as whole numbers allow,
 *  the angle genes at their middle value. */
export function exampleGenome(layout: GenomeLayout): number[] {
  if (isPaperLayout(layout)) return [...EXAMPLE_GENOME];
  const [, hi] = layout.wheel;
  const genes: number[] = [];
  for (let t = 0; t < layout.nTypes; t++) for (let s = 0; s < layout.nStates; s++) genes.push(s === 0 ? hi : 0.5 * hi, s === 0 ? 0.7 * hi : -0.5 * hi);
  const each = Math.floor(layout.nAgents / layout.nTypes);
  for (let t = 0; t < layout.nTypes - 1; t++) genes.push(each / layout.nAgents);
  for (let a = 0; a < nAngleGenes(layout); a++) genes.push(layout.angles[Math.floor(layout.angles.length / 2)]);
  return genes;
}

/** Human name of a gene: "type A, wheel left, sensor off" etc. */
export function geneDescription(index: number, layout: GenomeLayout = PAPER_LAYOUT): string {
  if (isPaperLayout(layout) && index === 8) return "eta: fraction of type-A agents";
  const g = geneKind(layout, index);
  if (g.kind === "split") return `fraction of type-${LETTERS[g.type]} agents`;
  if (g.kind === "angle") return `sensor ${g.sensor}'s mounting angle (radians)`;
  return `type ${LETTERS[g.type]}, ${g.side} wheel, ${stateDescription(g.state, layout.nStates)}`;
}

/** What sensor state ``s`` means: state s = sum of bit_k << k (sensor 0 is bit 0). */
export function stateDescription(s: number, nStates: number): string {
  if (nStates === 2) return s === 0 ? "nothing seen" : "agent seen";
  const seen = [0, 1].filter((k) => (s >> k) & 1).map((k) => `sensor ${k}`);
  return seen.length ? `${seen.join(" and ")} see${seen.length === 1 ? "s" : ""} an agent` : "nothing seen";
}
