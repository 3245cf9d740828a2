// The playground's editor state and the pure steps between its values: the genome, the text
// of it in the paper's notation (which may be mid-edit and invalid), the run size.

import { agentCounts, formatGenome, GenomeParseError, parseGenome } from "./genome";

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
}

export function editor(genome: readonly number[], seed: string, agents: string, steps: string): EditorState {
  return { genome, text: formatGenome(genome), textError: "", seed, agents, steps, agentLimits: null, stepLimits: null };
}

/** The genome field was edited: a valid text moves the sliders, an invalid one says why. */
export function typed(st: EditorState, text: string): EditorState {
  try {
    return { ...st, genome: parseGenome(text), text, textError: "" };
  } catch (e) {
    return { ...st, text, textError: e instanceof GenomeParseError ? e.message : String(e) };
  }
}

/** Slider ``i`` moved to ``value`` (eta's slider counts type-A agents out of 24). */
export function slid(st: EditorState, i: number, value: number): EditorState {
  const genome = st.genome.map((g, j) => (j !== i ? g : i === 8 ? value / 24 : Number(value.toFixed(2))));
  return { ...st, genome, text: formatGenome(genome), textError: "" };
}

/** A slider's position for gene ``i``. */
export function sliderValue(genome: readonly number[], i: number): string {
  return String(i === 8 ? Math.round(genome[i] * 24) : genome[i]);
}

/** "6 type-A (red) and 18 type-B (green) agents" for the run size, or "" without one. */
export function countsText(st: EditorState): string {
  const n = Number(st.agents);
  if (!(n >= 2)) return "";
  const [a, b] = agentCounts(st.genome[8], n);
  return `${a} type-A (red) and ${b} type-B (green) agents`;
}

/** The server's run-size limits, and its defaults where the link gave none. */
export function withServerRunSize(st: EditorState, defaults: Record<string, unknown>, agentLimits: readonly number[], stepLimits: readonly number[]): EditorState {
  const fill = (value: string, name: string) => (value || typeof defaults[name] !== "number" ? value : String(defaults[name]));
  return { ...st, agents: fill(st.agents, "n_agents"), steps: fill(st.steps, "steps"), agentLimits, stepLimits };
}
