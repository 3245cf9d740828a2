// Parsing and formatting the paper's genome notation, e.g. [0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 8/24].

export const GENE_NAMES = [
  "vA_l0", "vA_r0", "vA_l1", "vA_r1", "vB_l0", "vB_r0", "vB_l1", "vB_r1", "eta",
] as const;

export class GenomeParseError extends Error {}

/** 9 numbers: the request schemas' genome (a tuple, so its length is part of the type). */
export type Genome = [number, number, number, number, number, number, number, number, number];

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

/** Parse "g0,...,g8" or "[..., 8/24]" into 9 numbers, with the backend's validation rules. */
export function parseGenome(text: string): Genome {
  let body = text.trim();
  if (body.startsWith("[") && body.endsWith("]")) body = body.slice(1, -1);
  const parts = body.includes(",") ? body.split(",") : body.split(/\s+/).filter(Boolean);
  const values = parts.map((p, i) => parseNumber(p, i));
  if (values.length !== 9) {
    throw new GenomeParseError(`a genome has exactly 9 genes [${GENE_NAMES.join(", ")}], got ${values.length}`);
  }
  values.slice(0, 8).forEach((v, i) => {
    if (v < -1 || v > 1) throw new GenomeParseError(`gene ${i} (${GENE_NAMES[i]}) is a wheel velocity in [-1, 1], got ${v}`);
  });
  const eta = values[8];
  if (!(eta > 0 && eta < 1)) throw new GenomeParseError(`gene 8 (eta) is the type-A fraction in (0, 1), got ${eta}`);
  return toGenome(values);
}

/** The paper's notation: velocities as decimals, eta as n/24 when exact. */
export function formatGenome(genome: readonly number[]): string {
  const vel = genome.slice(0, 8).map((v) => (Number.isInteger(v * 10) ? v.toFixed(1) : String(Number(v.toFixed(3)))));
  const n24 = genome[8] * 24;
  const eta = Math.abs(n24 - Math.round(n24)) < 1e-9 ? `${Math.round(n24)}/24` : String(Number(genome[8].toFixed(4)));
  return `[${[...vel, eta].join(", ")}]`;
}

/** (n_A, n_B) for a type-A fraction eta and N agents, as the backend computes them. */
export function agentCounts(eta: number, nAgents: number): [number, number] {
  const nA = Math.min(Math.max(Math.round(nAgents * eta), 1), nAgents - 1);
  return [nA, nAgents - nA];
}

/** A genome as a URL query value (the paper's notation, which parseGenome reads back). */
export function genomeParam(genome: readonly number[]): string {
  return formatGenome(genome).replace(/\s+/g, "");
}

/** The default playground genome: the paper's Eye behaviour. */
export const EXAMPLE_GENOME: readonly number[] = [0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8 / 24];

/** Human name of a gene: "type A, wheel left, sensor off" etc. */
export function geneDescription(index: number): string {
  if (index === 8) return "eta: fraction of type-A agents";
  const type = index < 4 ? "A" : "B";
  const wheel = index % 2 === 0 ? "left" : "right";
  const sensor = index % 4 < 2 ? "nothing seen" : "agent seen";
  return `type ${type}, ${wheel} wheel, ${sensor}`;
}
