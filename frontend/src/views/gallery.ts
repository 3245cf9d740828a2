// Gallery: the paper's 23 behaviours with description, genome and GIF; a mark on those the
// current taxonomy has found; "Open in playground".

import type { GalleryItem } from "../api/client";
import { formatGenome, genomeParam } from "../lib/genome";
import { routePath } from "../lib/router";
import { foundLabels } from "../lib/taxonomy";
import type { AppContext, View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { gifImage } from "../ui/tile";

export function galleryView(ctx: AppContext): View {
  const grid = h("div", { class: "gallery-grid" }, h("p", { class: "muted" }, "Loading the gallery…"));
  const summary = h("p", { class: "intro" });
  const el = h(
    "div",
    { class: "screen gallery" },
    h("div", { class: "screen-head" }, h("h1", {}, "The paper's 23 behaviours"), summary),
    grid,
  );
  let items: GalleryItem[] = [];
  let found = new Set<string>();

  const render = (): void => {
    const tax = ctx.taxonomies.current;
    const n = items.filter((b) => found.has(b.name.toLowerCase())).length;
    summary.textContent = tax
      ? `${n} of ${items.length} found in the taxonomy “${tax.name}” (marked ✓). Open one in the playground to vary it.`
      : `Open one in the playground to vary it.`;
    replace(
      grid,
      items.map((b) => {
        const isFound = found.has(b.name.toLowerCase());
        const query = { genome: genomeParam(b.genome), seed: String(b.seed), agents: String(b.n_agents), steps: String(b.steps), name: b.name };
        const img = gifImage(b.gif_url, `${b.name}: animated simulation`, 300);
        img.loading = "lazy";
        return h(
          "article",
          { class: `card${isFound ? " found" : ""}`, "aria-label": b.name, "data-slug": b.slug },
          img,
          h("div", { class: "card-body" },
            h("h2", {}, b.name, isFound ? h("span", { class: "badge found-badge", title: "found in the current taxonomy" }, "✓ found") : null),
            h("p", {}, b.description),
            h("code", { class: "genome" }, formatGenome(b.genome)),
            // The name is in the link's text (hidden), so what is read starts with what is shown.
            h("a", { class: "button", href: routePath("playground", null, query) }, "Open", h("span", { class: "visually-hidden" }, ` ${b.name}`), " in playground"),
          ),
        );
      }),
    );
  };

  const loadFound = async (): Promise<void> => {
    const id = ctx.taxonomies.currentId;
    found = id === null ? new Set() : foundLabels((await ctx.api.taxonomy(id)).discoveries);
  };

  void (async () => {
    try {
      [items] = await Promise.all([ctx.api.gallery(), loadFound()]);
      render();
    } catch (e) {
      replace(grid, h("p", { class: "error-text" }, "Could not load the gallery."));
      ctx.notify.error(e, "Loading the gallery");
    }
  })();
  const off = ctx.taxonomies.onChange(() => void loadFound().then(render).catch((e) => ctx.notify.error(e)));
  return { el, destroy: off };
}
