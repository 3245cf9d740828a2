// The behaviour map: an archive projected to 2-D (PCA), coloured by generation or cluster,
// saved discoveries ringed; clicking a point plays that swarm. One state object (MapState) and
// one lit-html template around the canvas, which is painted from the points.

import type { Api } from "../api/client";
import type { MapPoint } from "../lib/mapPoints";
import { toGenome } from "../lib/genome";
import { PAPER, withModel } from "../lib/models";
import { fitPoints, nearestPoint, pca2d } from "../lib/pca";
import { html, nothing, render, type TemplateResult } from "lit-html";
import { h } from "./dom";
import { gif } from "./tile";

export type { MapPoint };

export interface MapOptions {
  colourBy: "generation" | "cluster";
  /** Resolves a point without a GIF URL to one (e.g. through POST /api/simulations). */
  resolveGif?: (p: MapPoint) => Promise<string>;
  onError?: (e: unknown) => void;
}

const W = 420;
const H = 260;
// 20 distinct colours (k = 20 clusters by default), dark and light of 10 hues alternating.
const CATEGORICAL = [
  "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#79706e",
  "#a0cbe8", "#ffbe7d", "#8cd17d", "#b6992d", "#499894", "#86bcb6", "#d37295", "#fabfd2", "#d4a6c8", "#bab0ac",
];

/** Colour of a group: a blue-to-yellow ramp for generations, a categorical palette for clusters. */
export function groupColour(group: number, maxGroup: number, by: MapOptions["colourBy"]): string {
  if (by === "cluster") return CATEGORICAL[((group % CATEGORICAL.length) + CATEGORICAL.length) % CATEGORICAL.length];
  const t = maxGroup > 0 ? group / maxGroup : 0;
  const hue = 250 - 190 * t; // blue (early) to yellow-green (late)
  return `hsl(${hue.toFixed(0)} 70% ${(42 + 12 * t).toFixed(0)}%)`;
}

/** A resolver that simulates a point's run (POST /api/simulations) to get its animation. */
export function simulatedGif(api: Api, params: Record<string, unknown>): (p: MapPoint) => Promise<string> {
  // a session under another model than the paper's stores it in its params; its runs are its N
  const model = params.model;
  const genome = (g: readonly number[]) => (model === undefined || model === PAPER ? toGenome(g) : [...g]);
  return async (p) => (await api.simulate(withModel({ genome: genome(p.genome), seed: p.seed, n_agents: Number(params.n_agents), steps: Number(params.steps) }, model))).gif_url;
}

type Preview = { kind: "hint" } | { kind: "loading" } | { kind: "failed" } | { kind: "playing"; url: string; title: string };

/** What the map shows beside its canvas. */
interface MapState {
  /** How many behaviours are on it (null before the first setPoints). */
  count: number | null;
  caption: string;
  preview: Preview;
}

export class BehaviourMap {
  readonly el: HTMLElement;
  private points: MapPoint[] = [];
  private screen: [number, number][] = [];
  private state: MapState = { count: null, caption: "No behaviours yet.", preview: { kind: "hint" } };

  constructor(private readonly opts: MapOptions) {
    this.el = h("section", { class: "panel map", "aria-label": "Behaviour map" });
    this.update({});
  }

  private canvas(): HTMLCanvasElement | null {
    return this.el.querySelector("canvas");
  }

  private update(patch: Partial<MapState>): void {
    this.state = { ...this.state, ...patch };
    render(this.template(this.state), this.el);
  }

  private template(st: MapState): TemplateResult {
    const p = st.preview;
    const preview =
      p.kind === "hint"
        ? html`<p class="muted">Click a point to play that swarm.</p>`
        : p.kind === "loading"
          ? html`<p class="muted">Simulating that swarm…</p>`
          : p.kind === "failed"
            ? html`<p class="error-text">Could not play it.</p>`
            : html`${gif(p.url, p.title, 160)}<p class="map-title">${p.title}</p>`;
    const hover = (e: MouseEvent) => {
      const c = e.currentTarget as HTMLCanvasElement;
      const i = this.hit(e);
      c.title = i >= 0 ? this.points[i].title : "";
      c.style.cursor = i >= 0 ? "pointer" : "default";
    };
    return html`<h2>Behaviour map</h2>
      <div class="map-body">
        <canvas class="map-canvas" width=${W} height=${H} role="img" aria-label=${st.count === null ? "Behaviour map" : `Behaviour map of ${st.count} behaviours`} data-points=${st.count ?? nothing} @click=${(e: MouseEvent) => this.click(e)} @mousemove=${hover}></canvas>
        <div class="map-side"><p class="map-caption">${st.caption}</p><div class="map-preview">${preview}</div></div>
      </div>`;
  }

  setPoints(points: MapPoint[], note = ""): void {
    this.points = points;
    const n = points.length;
    const dims = points[0]?.vector.length ?? 0;
    let explained: [number, number] = [0, 0];
    this.screen = [];
    if (n >= 2) {
      const proj = pca2d(points.map((p) => p.vector));
      explained = proj.explained;
      this.screen = fitPoints(proj.points, W, H);
    } else if (n === 1) this.screen = [[W / 2, H / 2]];
    const saved = points.filter((p) => p.saved).length;
    const pct = (x: number): string => `${Math.round(100 * x)}%`;
    const caption = n
      ? `${n} behaviours (${dims}-d, PCA: ${pct(explained[0])} + ${pct(explained[1])} of variance), coloured by ${this.opts.colourBy}; ${saved} saved (ringed).${note ? ` ${note}` : ""}`
      : `No behaviours yet.${note ? ` ${note}` : ""}`;
    this.update({ count: n, caption });
    this.paint();
  }

  /** Paint the points on the canvas (a canvas has no DOM to render: it is drawn). */
  private paint(): void {
    const ctx = this.canvas()?.getContext("2d");
    if (!ctx) return;
    ctx.clearRect(0, 0, W, H);
    ctx.fillStyle = "#fbfbfd";
    ctx.fillRect(0, 0, W, H);
    const maxGroup = this.points.reduce((m, p) => Math.max(m, p.group), 0);
    const r = this.points.length > 1000 ? 2.2 : 3.5;
    // the saved points last, so thousands of others never hide them
    const order = this.points.map((_, i) => i).sort((a, b) => Number(this.points[a].saved) - Number(this.points[b].saved));
    order.forEach((i) => {
      const p = this.points[i];
      const [x, y] = this.screen[i];
      ctx.beginPath();
      ctx.arc(x, y, p.saved ? 5 : r, 0, 2 * Math.PI);
      ctx.fillStyle = groupColour(p.group, maxGroup, this.opts.colourBy);
      ctx.globalAlpha = 0.85;
      ctx.fill();
      ctx.globalAlpha = 1;
      if (p.saved) {
        ctx.lineWidth = 2;
        ctx.strokeStyle = "#111";
        ctx.beginPath();
        ctx.arc(x, y, 8, 0, 2 * Math.PI);
        ctx.stroke();
      }
    });
  }

  private hit(e: MouseEvent): number {
    const r = (e.currentTarget as HTMLCanvasElement).getBoundingClientRect();
    const x = ((e.clientX - r.left) * W) / r.width;
    const y = ((e.clientY - r.top) * H) / r.height;
    return nearestPoint(this.screen, x, y, 9);
  }

  /** Play point ``i`` in the preview (public so keyboard users and tests can reach it). */
  async play(i: number): Promise<void> {
    const p = this.points[i];
    if (!p) return;
    let url = p.gifUrl;
    if (!url && this.opts.resolveGif) {
      this.update({ preview: { kind: "loading" } });
      try {
        url = await this.opts.resolveGif(p);
        p.gifUrl = url;
      } catch (e) {
        this.update({ preview: { kind: "failed" } });
        this.opts.onError?.(e);
        return;
      }
    }
    if (url) this.update({ preview: { kind: "playing", url, title: p.title } });
  }

  private click(e: MouseEvent): void {
    const i = this.hit(e);
    if (i >= 0) void this.play(i);
  }
}
