// The playground's editor state and the pure steps between its values: the genome, the text
// of it in the paper's notation (which may be mid-edit and invalid), the run size, and the
// capability model's layout that says what each gene is (the paper's by default).

import { agentCounts, exampleGenome, formatGenome, geneKind, GenomeParseError, isPaperLayout, nSplitGenes, nWheelGenes, PAPER_LAYOUT, parseGenome, typeCounts, type GenomeLayout } from "./genome";

export interface EditorState {
  genome: readonly number[];
  /** The genome field's text: the genome in the paper's notation, or what is being typed. */
  text: string;
  /** Why ``text`` is not a genome ("" when it is). */
  textError: string;
  seed: string;
  agents: string;
  steps: string;
  /** The server's limits of the run size, [min, max]. */
  agentLimits: readonly number[] | null;
  stepLimits: readonly number[] | null;
  /** What each gene is (the chosen model's layout). */
  layout: GenomeLayout;
}

export function editor(genome: readonly number[], seed: string, agents: string, steps: string, layout: GenomeLayout = PAPER_LAYOUT): EditorState {
  return { genome, text: formatGenome(genome, layout), textError: "", seed, agents, steps, agentLimits: null, stepLimits: null, layout };
}

/** The paper's eta slider: type-A agents out of 24, as before capability models. */
const paperSlider = (l: GenomeLayout) => isPaperLayout(l) && l.nAgents === 24;

/** Another model was chosen: its example genome, its N; the seed and steps stay. */
export function withLayout(st: EditorState, layout: GenomeLayout, genome: readonly number[] = exampleGenome(layout)): EditorState {
  const agents = layout === PAPER_LAYOUT ? st.agents : String(layout.nAgents);
  return { ...st, layout, genome, text: formatGenome(genome, layout), textError: "", agents };
}

/** The genome field was edited: a valid text moves the sliders, an invalid one says why. */
export function typed(st: EditorState, text: string): EditorState {
  try {
    return { ...st, genome: parseGenome(text, st.layout), text, textError: "" };
  } catch (e) {
    return { ...st, text, textError: e instanceof GenomeParseError ? e.message : String(e) };
  }
}

/** The range of gene ``i``'s slider: wheel speeds in steps of 0.05, a type's agents (the
 *  paper's eta: type-A agents of 24), an angle gene's index into its values. */
export function sliderRange(l: GenomeLayout, i: number): { min: number; max: number; step: number } {
  const g = geneKind(l, i);
  if (g.kind === "wheel") return { min: l.wheel[0], max: l.wheel[1], step: 0.05 };
  if (g.kind === "angle") return { min: 0, max: Math.max(l.angles.length - 1, 0), step: 1 };
  return { min: 1, max: l.nAgents - (l.nTypes - 1), step: 1 };
}

/** A type's agents moved to ``n``: clamped so every later type keeps an agent. */
function splitFraction(st: EditorState, t: number, n: number): number {
  const l = st.layout;
  const counts = typeCounts(st.genome, l);
  const others = counts.slice(0, l.nTypes - 1).reduce((a, b) => a + b, 0) - counts[t];
  return Math.min(Math.max(Math.round(n), 1), l.nAgents - 1 - others) / l.nAgents;
}

/** Slider ``i`` moved to ``value`` (a split slider counts its type's agents; the paper's eta
 *  slider type-A agents out of 24; an angle slider is an index into the angle values). */
export function slid(st: EditorState, i: number, value: number): EditorState {
  const l = st.layout;
  const g = geneKind(l, i);
  const next = (): number => {
    if (g.kind === "wheel") return Number(value.toFixed(2));
    if (g.kind === "angle") return l.angles[Math.round(value)] ?? st.genome[i];
    return paperSlider(l) ? value / 24 : splitFraction(st, g.type, value);
  };
  const v = next();
  const genome = st.genome.map((x, j) => (j === i ? v : x));
  return { ...st, genome, text: formatGenome(genome, l), textError: "" };
}

/** A slider's position for gene ``i``. */
export function sliderValue(genome: readonly number[], i: number, l: GenomeLayout = PAPER_LAYOUT): string {
  const g = geneKind(l, i);
  if (g.kind === "wheel") return String(genome[i]);
  if (g.kind === "angle") {
    const near = l.angles.reduce((best, a, k) => (Math.abs(a - genome[i]) < Math.abs(l.angles[best] - genome[i]) ? k : best), 0);
    return String(near);
  }
  return paperSlider(l) ? String(Math.round(genome[i] * 24)) : String(typeCounts(genome, l)[g.type]);
}

/** The gene indices of type ``t``'s controller, state by state: ``[S][2]`` (left, right). */
export function controllerGenes(l: GenomeLayout, t: number): number[][] {
  return Array.from({ length: l.nStates }, (_, s) => [0, 1].map((side) => (t * l.nStates + s) * 2 + side));
}

/** The split genes' indices (M - 1) and the angle genes' (A). */
export function splitGenes(l: GenomeLayout): number[] {
  return Array.from({ length: nSplitGenes(l) }, (_, t) => nWheelGenes(l) + t);
}

export function angleGenes(l: GenomeLayout): number[] {
  const start = nWheelGenes(l) + nSplitGenes(l);
  return Array.from({ length: l.names.length - start }, (_, j) => start + j);
}

const LETTERS = "ABCD";

/** "6 type-A (red) and 18 type-B (green) agents" for the paper's run size (or "" without
 *  one); "8 type-A, 8 type-B and 8 type-C agents" under another model (its own N). */
export function countsText(st: EditorState): string {
  const l = st.layout;
  if (l === PAPER_LAYOUT) {
    const n = Number(st.agents);
    if (!(n >= 2)) return "";
    const [a, b] = agentCounts(st.genome[8], n);
    return `${a} type-A (red) and ${b} type-B (green) agents`;
  }
  const parts = typeCounts(st.genome, l).map((c, t) => `${c} type-${LETTERS[t]}`);
  const list = parts.length > 1 ? `${parts.slice(0, -1).join(", ")} and ${parts[parts.length - 1]}` : parts[0];
  return `${list} agents`;
}

/** The server's run-size limits, and its defaults where the link gave none. */
export function withServerRunSize(st: EditorState, defaults: Record<string, unknown>, agentLimits: readonly number[], stepLimits: readonly number[]): EditorState {
  const fill = (value: string, name: string) => (value || typeof defaults[name] !== "number" ? value : String(defaults[name]));
  return { ...st, agents: fill(st.agents, "n_agents"), steps: fill(st.steps, "steps"), agentLimits, stepLimits };
}
