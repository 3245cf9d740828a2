// The heat map of a robustness report: one row per perturbation (noise, wheel gains, delay), one
// column per swarm size; each cell the share of runs that kept the behaviour and its interval.

export interface RobustnessCell {
  n_agents: number;
  false_positive: number;
  false_negative: number;
  gain_spread: number;
  delay: number;
  runs: number;
  same: number;
  share: number;
  low: number;
  high: number;
}

export interface HeatRow {
  /** "noise 5 % / 5 % · gains ±0.10 · delay 2" */
  label: string;
  /** One cell per size of ``sizes`` (null where the grid has no such condition). */
  cells: (RobustnessCell | null)[];
}

export interface HeatMap {
  sizes: number[];
  rows: HeatRow[];
}

const pct = (x: number): string => `${Math.round(100 * x)} %`;

export function perturbationText(c: RobustnessCell): string {
  const noise = c.false_positive === 0 && c.false_negative === 0 ? "no noise" : `noise ${pct(c.false_positive)} / ${pct(c.false_negative)}`;
  const gains = c.gain_spread === 0 ? "exact gains" : `gains ±${c.gain_spread.toFixed(2)}`;
  const delay = c.delay === 0 ? "no delay" : `delay ${c.delay}`;
  return `${noise} · ${gains} · ${delay}`;
}

/** The cells grouped into rows (in the report's order) and columns (sizes, ascending). */
export function heatMap(conditions: readonly RobustnessCell[]): HeatMap {
  const sizes = [...new Set(conditions.map((c) => c.n_agents))].sort((a, b) => a - b);
  const rows = new Map<string, HeatRow>();
  for (const c of conditions) {
    const label = perturbationText(c);
    let row = rows.get(label);
    if (!row) {
      row = { label, cells: sizes.map(() => null) };
      rows.set(label, row);
    }
    row.cells[sizes.indexOf(c.n_agents)] = c;
  }
  return { sizes, rows: [...rows.values()] };
}

/** The hover text of a cell: what ran, how many kept the behaviour, the 95 % interval. */
export function cellTitle(c: RobustnessCell): string {
  return `N = ${c.n_agents}, ${perturbationText(c)}: ${c.same} of ${c.runs} runs kept the behaviour (${pct(c.share)}), 95 % CI ${pct(c.low)} – ${pct(c.high)}`;
}

/** A light background from red (share 0) to green (share 1): dark text stays legible. */
export function cellColour(share: number): string {
  const s = Math.min(1, Math.max(0, share));
  return `hsl(${Math.round(120 * s)}, 60%, 84%)`;
}
