// The playground's controller editor for any capability model: for each type its wheel speeds
// per sensor state (2^K states, K = 1 or 2 sensors), the agents of each type (the split), and
// the angle genes of a model with a sensor at an angle. The paper's model shows the paper's
// editor (Type A, Type B, the population ratio eta) as before.

import { html, nothing, type TemplateResult } from "lit-html";
import type { ModelSummary } from "../api/models";
import { formatNumber } from "../lib/format";
import { isPaper } from "../lib/models";
import { geneDescription, stateDescription, typeCounts } from "../lib/genome";
import { angleGenes, controllerGenes, countsText, sliderRange, sliderValue, splitGenes, type EditorState } from "../lib/playgroundState";

const PI = Math.PI;

/** An angle as "3π/8 (67.5°)" when it is a multiple of π/8, else radians and degrees. */
export function angleText(a: number): string {
  const k = a / (PI / 8);
  const deg = `${formatNumber((a * 180) / PI, 1)}°`;
  if (Math.abs(k - Math.round(k)) > 1e-9) return `${formatNumber(a, 3)} rad (${deg})`;
  const r = Math.round(k);
  return `${r === 0 ? "0" : `${r === 1 ? "" : r === -1 ? "-" : r}π/8`} (${deg})`;
}

export interface EditorProps {
  st: EditorState;
  model: ModelSummary;
  onSlide: (i: number, value: number) => void;
}

function gene(p: EditorProps, i: number, label: string, shown: string): TemplateResult {
  const { st } = p;
  const r = sliderRange(st.layout, i);
  const moved = (e: Event) => p.onSlide(i, Number((e.currentTarget as HTMLInputElement).value));
  const what = geneDescription(i, st.layout);
  return html`<label class="gene" for="gene-${i}" title=${what}><span class="gene-name">${label}</span>
    <input type="range" id="gene-${i}" min=${r.min} max=${r.max} step=${r.step} aria-label="${st.layout.names[i]}: ${what}" .value=${sliderValue(st.genome, i, st.layout)} @input=${moved} />
    <output for="gene-${i}" class="gene-value">${shown}</output></label>`;
}

/** A wheel speed's slider: the paper's gene name, or under a state's heading its side. */
function wheel(p: EditorProps, i: number, named: boolean): TemplateResult {
  return gene(p, i, named ? p.st.layout.names[i] : i % 2 === 0 ? "left" : "right", p.st.genome[i].toFixed(2));
}

/** Type ``t``'s controller: (left, right) per sensor state, a state's name above its pair. */
function controller(p: EditorProps, t: number): TemplateResult {
  const { layout } = p.st;
  const letter = p.model.type_letters[t] ?? String(t);
  const colour = p.model.type_colours[t] ?? "#888888";
  const named = isPaper(p.model);
  const states = controllerGenes(layout, t).map(
    (pair, s) => html`${named ? nothing : html`<span class="state-name">state ${s}: ${stateDescription(s, layout.nStates)}</span>`}${pair.map((i) => wheel(p, i, named))}`,
  );
  // the paper's dots keep their stylesheet colours; another model's are its legend's
  const dot = isPaper(p.model) ? html`<span class="dot dot-${letter.toLowerCase()}"></span>` : html`<span class="dot" style="background:${colour}"></span>`;
  return html`<div class="gene-group" data-type=${letter}><h2 class="sub-small">${dot}Type ${letter} controller</h2>${states}</div>`;
}

/** The paper's population ratio, as before: eta's slider counts type-A agents out of 24. */
function paperRatio(p: EditorProps): TemplateResult {
  const g = p.st.genome[8];
  return html`<div class="gene-group eta-group"><h2 class="sub-small">Population ratio</h2>${gene(p, 8, "eta", `${formatNumber(g * 24, 2)}/24`)}<span class="muted">${countsText(p.st)}</span></div>`;
}

/** The agents of each type (the split): a slider per type but the last, which takes the rest. */
function split(p: EditorProps): TemplateResult | typeof nothing {
  const { layout, genome } = p.st;
  if (layout.nTypes < 2) return html`<div class="gene-group eta-group"><h2 class="sub-small">Agents</h2><span class="muted">${layout.nAgents} agents of one type</span></div>`;
  const counts = typeCounts(genome, layout);
  const last = layout.nTypes - 1;
  const sliders = splitGenes(layout).map((i, t) => gene(p, i, `type ${p.model.type_letters[t]}`, String(counts[t])));
  return html`<div class="gene-group eta-group"><h2 class="sub-small">Agents per type (N = ${layout.nAgents})</h2>${sliders}
    <span class="muted" data-testid="last-type-count">type ${p.model.type_letters[last]} takes the rest: ${counts[last]}</span><span class="muted">${countsText(p.st)}</span></div>`;
}

function angles(p: EditorProps): TemplateResult | typeof nothing {
  const genes = angleGenes(p.st.layout);
  if (!genes.length) return nothing;
  return html`<div class="gene-group eta-group"><h2 class="sub-small">Sensor angles</h2>${genes.map((i) => gene(p, i, p.st.layout.names[i], angleText(p.st.genome[i])))}</div>`;
}

/** Every gene of the model, grouped by what it is. */
export function controllerEditor(p: EditorProps): TemplateResult {
  const { layout } = p.st;
  const types = Array.from({ length: layout.nTypes }, (_, t) => controller(p, t));
  const paper = layout.names[8] === "eta" && layout.nAgents === 24 && layout.nTypes === 2 && layout.nStates === 2;
  return html`<div class="genes" data-genes=${layout.names.length}>${types}${paper ? paperRatio(p) : split(p)}${angles(p)}</div>`;
}
