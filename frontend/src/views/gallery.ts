// Gallery: the paper's 23 behaviours with description, genome and GIF; a mark on those the
// current taxonomy has found; "Open in playground". One state object, one lit-html template.

import { html, render, type TemplateResult } from "lit-html";
import type { GalleryItem } from "../api/client";
import { formatGenome, genomeParam } from "../lib/genome";
import { routePath } from "../lib/router";
import { foundLabels } from "../lib/taxonomy";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";
import { gif } from "../ui/tile";

interface GalleryState {
  items: readonly GalleryItem[] | null;
  failed: boolean;
  /** Lower-case names of the behaviours the current taxonomy has found. */
  found: ReadonlySet<string>;
  taxonomy: string | null;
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

export function galleryTemplate(st: GalleryState): TemplateResult {
  const items = st.items ?? [];
  const n = items.filter((b) => st.found.has(b.name.toLowerCase())).length;
  const summary = st.taxonomy ? `${n} of ${items.length} found in the taxonomy “${st.taxonomy}” (marked ✓). Open one in the playground to vary it.` : "Open one in the playground to vary it.";
  const grid = st.failed ? html`<p class="error-text">Could not load the gallery.</p>` : st.items === null ? html`<p class="muted">Loading the gallery…</p>` : items.map((b) => card(b, st.found.has(b.name.toLowerCase())));
  return html`<div class="screen-head"><h1>The paper's 23 behaviours</h1><p class="intro">${st.items === null ? "" : summary}</p></div>
    <div class="gallery-grid">${grid}</div>`;
}

export function galleryView(ctx: AppContext): View {
  const el = h("div", { class: "screen gallery" });
  let state: GalleryState = { items: null, failed: false, found: new Set(), taxonomy: null };
  const update = (patch: Partial<GalleryState>): void => {
    state = { ...state, ...patch };
    render(galleryTemplate(state), el);
  };
  const loadFound = async (): Promise<Partial<GalleryState>> => {
    const id = ctx.taxonomies.currentId;
    const found = id === null ? new Set<string>() : foundLabels((await ctx.api.taxonomy(id)).discoveries);
    return { found, taxonomy: ctx.taxonomies.current?.name ?? null };
  };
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
