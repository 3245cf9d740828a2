// Exports a lab can use: the animation as GIF / MP4 / WebM (playground) and a saved discovery's
// controllers on a differential-drive robot with the run's start poses (taxonomy). Each widget
// owns its small state and draws itself; the views embed the element with one hook line.

import { html, nothing, render, type TemplateResult } from "lit-html";
import type { Schemas } from "../api/client";
import { formatNumber } from "../lib/format";
import {
  ANIMATION_FORMATS,
  animationProblem,
  animationUrl,
  controllersUrl,
  startPosesUrl,
  type AnimationFormat,
  type AnimationOptions,
  type RobotForm,
} from "../lib/exports";
import { h } from "./dom";

type Controllers = Schemas["ControllersPublic"];
type RobotPreset = Schemas["RobotPublic"];

const KEEP = 32; // widgets kept for re-renders of the same result (oldest dropped first)
const animations = new Map<string, HTMLElement>();
const robots = new Map<string, HTMLElement>();

function remember<V>(cache: Map<string, V>, key: string, value: V): V {
  cache.set(key, value);
  if (cache.size > KEEP) cache.delete(cache.keys().next().value as string);
  return value;
}

/** A format picker (GIF default), frame rate, size and a download link for a render. */
export function animationExport(gifUrl: string, size = 300): HTMLElement {
  const known = animations.get(gifUrl);
  if (known) return known;
  const el = h("div", { class: "export-animation" });
  const st: AnimationOptions = { format: "gif", fps: 25, size };
  const set = (patch: Partial<AnimationOptions>) => {
    Object.assign(st, patch);
    draw();
  };
  const num = (e: Event) => Number((e.currentTarget as HTMLInputElement).value);
  const draw = () => {
    const problem = animationProblem(st);
    const ext = st.format;
    render(
      html`<fieldset class="export"><legend>Download the animation</legend>
        <label>Format <select aria-label="Animation format" @change=${(e: Event) => set({ format: (e.currentTarget as HTMLSelectElement).value as AnimationFormat })}>
          ${ANIMATION_FORMATS.map((f) => html`<option value=${f} ?selected=${st.format === f}>${f.toUpperCase()}</option>`)}</select></label>
        <label>Frames/s <input type="number" min="1" max="60" step="1" aria-label="Frame rate (frames per second)" .value=${String(st.fps)} @input=${(e: Event) => set({ fps: num(e) })} /></label>
        <label>Size <input type="number" min="32" max="1000" step="2" aria-label="Size in pixels" .value=${String(st.size)} @input=${(e: Event) => set({ size: num(e) })} /></label>
        ${problem
          ? html`<p class="field-error" role="alert">${problem}</p>`
          : html`<a class="button" href=${animationUrl(gifUrl, st)} download="swarm.${ext}">Download ${ext.toUpperCase()}</a>`}
        ${st.format === "gif" ? nothing : html`<p class="muted small">MP4 is H.264, WebM is VP9; made on the server the first time (a few seconds).</p>`}
      </fieldset>`,
      el,
    );
  };
  draw();
  return remember(animations, gifUrl, el);
}

let presets: Promise<RobotPreset[]> | null = null;

async function json<T>(url: string): Promise<T> {
  const r = await fetch(url, { credentials: "same-origin" });
  const body = (await r.json().catch(() => ({}))) as { detail?: string };
  if (!r.ok) throw new Error(body.detail ?? `${url}: HTTP ${r.status}`);
  return body as T;
}

function entriesTable(c: Controllers): TemplateResult {
  return html`<table class="vectors" aria-label="Controllers on the robot"><thead><tr>${["type", "sensor", "v (m/s)", "ω (rad/s)", "warnings"].map((x) => html`<th>${x}</th>`)}</tr></thead>
    <tbody>${c.entries.map((e) => html`<tr><th>${e.type}</th><td>${e.sensor}</td><td>${formatNumber(e.v, 4)}</td><td>${formatNumber(e.omega, 4)}</td><td class="small">${e.warnings.join("; ")}</td></tr>`)}</tbody></table>`;
}

type Checked = { kind: "idle" } | { kind: "busy" } | { kind: "done"; c: Controllers } | { kind: "failed"; detail: string };

/** A discovery's controllers on a robot (preset or limits): check, then JSON / CSV / poses. */
export function robotExport(discoveryId: number): HTMLElement {
  const known = robots.get(String(discoveryId));
  if (known) return known;
  const el = remember(robots, String(discoveryId), h("details", { class: "robot-export" }));
  const form: RobotForm = { robot: "e-puck", wheel_radius: "", wheel_base: "", max_wheel_speed: "", dead_zone: "", speed_scale: "" };
  let list: RobotPreset[] = [];
  let checked: Checked = { kind: "idle" };
  const field = (k: keyof RobotForm, label: string) => {
    const preset = list.find((p) => p.name === form.robot);
    const hint = preset && k !== "robot" ? String(preset[k]) : "";
    return html`<label>${label} <input type="text" inputmode="decimal" size="7" aria-label=${label} placeholder=${hint} .value=${form[k]} @input=${(e: Event) => {
      form[k] = (e.currentTarget as HTMLInputElement).value;
      checked = { kind: "idle" };
      draw();
    }} /></label>`;
  };
  const check = async () => {
    checked = { kind: "busy" };
    draw();
    try {
      checked = { kind: "done", c: await json<Controllers>(controllersUrl(discoveryId, form, "json")) };
    } catch (e) {
      checked = { kind: "failed", detail: (e as Error).message };
    }
    draw();
  };
  const result = (): TemplateResult | typeof nothing => {
    if (checked.kind === "busy") return html`<p class="muted small">Converting…</p>`;
    if (checked.kind === "failed") return html`<p class="field-error" role="alert">${checked.detail}</p>`;
    if (checked.kind === "done") return html`${entriesTable(checked.c)}<p class="muted small">${checked.c.warning_count} warnings</p>`;
    return nothing;
  };
  const draw = () => {
    render(
      html`<summary>Robot export</summary>
        <label>Robot <select aria-label="Robot preset" @change=${(e: Event) => {
          form.robot = (e.currentTarget as HTMLSelectElement).value;
          checked = { kind: "idle" };
          draw();
        }}>${[...list.map((p) => p.name), "custom"].map((n) => html`<option value=${n} ?selected=${form.robot === n}>${n}</option>`)}</select></label>
        ${field("wheel_radius", "Wheel radius (m)")}${field("wheel_base", "Wheel base (m)")}${field("max_wheel_speed", "Max wheel speed (rad/s)")}${field("dead_zone", "Dead zone (rad/s)")}${field("speed_scale", "Speed of 1.0 (rad/s)")}
        <div class="disc-actions"><button type="button" class="subtle" @click=${() => void check()}>Check</button>
          <a class="button subtle" href=${controllersUrl(discoveryId, form, "json")} download="discovery-${discoveryId}-controllers.json">Controllers JSON</a>
          <a class="button subtle" href=${controllersUrl(discoveryId, form, "csv")} download="discovery-${discoveryId}-controllers.csv">Controllers CSV</a>
          <a class="button subtle" href=${startPosesUrl(discoveryId)} download="discovery-${discoveryId}-start-poses.csv">Start poses CSV</a></div>
        ${result()}`,
      el,
    );
  };
  presets ??= json<RobotPreset[]>("/api/robots").catch(() => []);
  void presets.then((p) => {
    list = p;
    draw();
  });
  draw();
  return el;
}
