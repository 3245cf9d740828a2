// Gallery: the paper's 23 behaviours with description, genome and GIF; a mark on those the
// current taxonomy has found; "Open in playground". A model picker shows instead the gallery of
// another capability model (docs/beyond-two-types.md). One state object, one lit-html template.

import { html, render, type TemplateResult } from "lit-html";
import type { GalleryItem, ModelGalleryPublic } from "../api/client";
import { formatGenome, genomeParam } from "../lib/genome";
import { routePath } from "../lib/router";
import { foundLabels } from "../lib/taxonomy";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";
import { gif } from "../ui/tile";

export const PAPER_GALLERY = "paper";
/** The models with a gallery until the server says otherwise (its answer names them all). */
const KNOWN_GALLERIES: readonly string[] = [PAPER_GALLERY, "three-types", "two-sensor"];

export interface GalleryState {
  items: readonly GalleryItem[] | null;
  failed: boolean;
  /** Lower-case names of the behaviours the current taxonomy has found. */
  found: ReadonlySet<string>;
  taxonomy: string | null;
  /** The model whose gallery is shown, and (for a model other than the paper's) its gallery. */
  model: string;
  other: ModelGalleryPublic | null;
  otherFailed: boolean;
  models: readonly string[];
}

function card(b: GalleryItem, found: boolean): TemplateResult {
  const query = { genome: genomeParam(b.genome), seed: String(b.seed), agents: String(b.n_agents), steps: String(b.steps), name: b.name };
  return html`<article class="card${found ? " found" : ""}" aria-label=${b.name} data-slug=${b.slug}>
    ${gif(b.gif_url, `${b.name}: animated simulation`, 300, true)}
    <div class="card-body">
      <h2>${b.name}${found ? html`<span class="badge found-badge" title="found in the current taxonomy">✓ found</span>` : ""}</h2>
      <p>${b.description}</p>
      <code class="genome">${formatGenome(b.genome)}</code>
      <!-- the name is in the link's text (hidden), so what is read starts with what is shown -->
      <a class="button" href=${routePath("playground", null, query)}>Open<span class="visually-hidden"> ${b.name}</span> in playground</a>
    </div>
  </article>`;
}

type ModelEntry = ModelGalleryPublic["entries"][number];

/** A genome of any model's layout, shown: tenths as decimals, a count fraction as n/N,
 * anything else (an angle) to 4 decimals. formatGenome is the paper's 9-gene notation. */
export function formatModelGenome(genome: readonly number[], nAgents: number): string {
  const show = (v: number): string => {
    if (Math.abs(v * 10 - Math.round(v * 10)) < 1e-9) return v.toFixed(1);
    const n = v * nAgents;
    if (Math.abs(n - Math.round(n)) < 1e-9) return `${Math.round(n)}/${nAgents}`;
    return String(Number(v.toFixed(4)));
  };
  return `[${genome.map(show).join(", ")}]`;
}

/** The genome as a URL query value, every gene at full precision (any model's layout). */
export function modelGenomeParam(genome: readonly number[]): string {
  return `[${genome.map((v) => String(v)).join(",")}]`;
}

function modelCard(b: ModelEntry, model: string): TemplateResult {
  // a genome means something only under its model, so the playground link names it
  const query = { model, genome: modelGenomeParam(b.genome), seed: String(b.seed), steps: String(b.steps), name: b.name };
  return html`<article class="card" aria-label=${b.name} data-slug=${b.slug} data-model=${model}>
    ${gif(b.gif_url, `${b.name}: animated simulation`, 240, true)}
    <div class="card-body">
      <h2>${b.name}</h2>
      <p>${b.description}</p>
      <p class="muted">Seed ${b.seed}. ${b.robustness ?? ""}</p>
      <code class="genome">${formatModelGenome(b.genome, b.n_agents)}</code>
      <a class="button" href=${routePath("playground", null, query)}>Open<span class="visually-hidden"> ${b.name}</span> in playground</a>
    </div>
  </article>`;
}

function picker(st: GalleryState, choose: (model: string) => void): TemplateResult {
  return html`<label class="gallery-model">Model
    <select aria-label="Gallery model" @change=${(e: Event) => choose((e.currentTarget as HTMLSelectElement).value)}>
      ${st.models.map((m) => html`<option value=${m} ?selected=${m === st.model}>${m === PAPER_GALLERY ? "paper (the 23 of the appendix)" : m}</option>`)}
    </select></label>`;
}

function otherTemplate(st: GalleryState): TemplateResult {
  const other = st.other;
  if (other === null) return html`<p class="muted">Loading the gallery…</p>`;
  if (other.entries.length === 0) return html`<p class="muted">${other.note ?? "This model has no gallery yet."}</p>`;
  return html`${other.entries.map((b) => modelCard(b, st.model))}`;
}

export function galleryTemplate(st: GalleryState, choose: (model: string) => void = () => undefined): TemplateResult {
  const head = (title: string, intro: string): TemplateResult =>
    html`<div class="screen-head"><h1>${title}</h1>${picker(st, choose)}<p class="intro">${intro}</p></div>`;
  if (st.model !== PAPER_GALLERY) {
    const n = st.other?.model.n_types;
    const intro = `Behaviours found under the ${st.model} model${n ? ` (${n} type${n === 1 ? "" : "s"})` : ""} that the paper's 23 do not have. Open one in the playground to vary it.`;
    const grid = st.otherFailed ? html`<p class="error-text">Could not load the gallery.</p>` : otherTemplate(st);
    return html`${head(`Beyond two types: ${st.model}`, intro)}<div class="gallery-grid">${grid}</div>`;
  }
  const items = st.items ?? [];
  const n = items.filter((b) => st.found.has(b.name.toLowerCase())).length;
  const summary = st.taxonomy ? `${n} of ${items.length} found in the taxonomy “${st.taxonomy}” (marked ✓). Open one in the playground to vary it.` : "Open one in the playground to vary it.";
  const grid = st.failed ? html`<p class="error-text">Could not load the gallery.</p>` : st.items === null ? html`<p class="muted">Loading the gallery…</p>` : items.map((b) => card(b, st.found.has(b.name.toLowerCase())));
  return html`${head("The paper's 23 behaviours", st.items === null ? "" : summary)}
    <div class="gallery-grid">${grid}</div>`;
}

export function galleryView(ctx: AppContext): View {
  const el = h("div", { class: "screen gallery" });
  let state: GalleryState = { items: null, failed: false, found: new Set(), taxonomy: null, model: PAPER_GALLERY, other: null, otherFailed: false, models: KNOWN_GALLERIES };
  const update = (patch: Partial<GalleryState>): void => {
    state = { ...state, ...patch };
    render(galleryTemplate(state, choose), el);
  };
  const loadFound = async (): Promise<Partial<GalleryState>> => {
    const id = ctx.taxonomies.currentId;
    const found = id === null ? new Set<string>() : foundLabels((await ctx.api.taxonomy(id)).discoveries);
    return { found, taxonomy: ctx.taxonomies.current?.name ?? null };
  };
  function choose(model: string): void {
    update({ model, other: null, otherFailed: false });
    if (model === PAPER_GALLERY) return;
    void ctx.api
      .modelGallery(model)
      .then((other) => {
        if (state.model === model) update({ other, models: other.models });
      })
      .catch((e: unknown) => {
        update({ otherFailed: true });
        ctx.notify.error(e, "Loading the gallery");
      });
  }
  update({});
  void Promise.all([ctx.api.gallery(), loadFound()])
    .then(([items, found]) => update({ items, ...found }))
    .catch((e: unknown) => {
      update({ failed: true });
      ctx.notify.error(e, "Loading the gallery");
    });
  const off = ctx.taxonomies.onChange(() => void loadFound().then(update).catch((e: unknown) => ctx.notify.error(e)));
  return { el, destroy: off };
}
