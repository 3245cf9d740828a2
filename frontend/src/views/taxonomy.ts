// Taxonomy: every discovery grouped by label (GIF, genome, seed, source); relabel, delete, note;
// rename / merge labels; JSON and CSV export; discovery counts per session, side by side.

import type { DiscoveryPublic, SessionState, SweepTablePublic, TaxonomyDetail } from "../api/client";
import { formatDate, plural, sourceText } from "../lib/format";
import { formatGenome, genomeParam } from "../lib/genome";
import { routePath, screenTitle, type Route } from "../lib/router";
import { countsByMode, groupByLabel, UNLABELLED, type LabelGroup } from "../lib/taxonomy";
import type { AppContext, View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { confirmDialog, promptText } from "../ui/dialogs";
import { pickLabel } from "../ui/labelPicker";
import { busy } from "../ui/notify";
import { sweepTablePanel } from "../ui/sweepTable";
import { gifImage } from "../ui/tile";

const COMPARED = ["hil-ns", "swarm-chemistry", "hil-rand", "automated"] as const;

/** Bars of distinct behaviours per session, grouped by mode (the paper's comparison figure). */
function comparison(sessions: SessionState[], taxonomyId: number): HTMLElement {
  const groups = countsByMode(sessions, taxonomyId, COMPARED);
  const max = Math.max(1, ...groups.flatMap((g) => g.sessions.map((s) => s.count)));
  if (!groups.some((g) => g.sessions.length)) return h("p", { class: "muted" }, "No sessions save into this taxonomy yet.");
  const bar = (mode: string, s: { id: number; seed: number; count: number }): HTMLElement =>
    h("a", { class: "bar-wrap", href: routePath(mode as (typeof COMPARED)[number], s.id), title: `session ${s.id} (seed ${s.seed}): ${s.count} distinct behaviours` },
      h("span", { class: "bar-value" }, String(s.count)),
      h("span", { class: `bar bar-${mode}`, style: `height:${Math.max(3, (100 * s.count) / max)}%` }),
      h("span", { class: "bar-label" }, `#${s.id}`));
  return h("div", { class: "compare", "data-testid": "compare" },
    groups.map((g) =>
      h("div", { class: "compare-group", "aria-label": `${screenTitle(g.mode)} sessions` },
        h("h3", { class: "sub-small" }, screenTitle(g.mode), h("span", { class: "muted" }, g.sessions.length ? ` mean ${g.mean.toFixed(1)}` : "")),
        g.sessions.length ? h("div", { class: "bars" }, g.sessions.map((s) => bar(g.mode, s))) : h("p", { class: "muted small" }, "no sessions"))));
}

type Run = (doing: string, work: () => Promise<unknown>, btn?: HTMLButtonElement) => Promise<void>;

function button(text: string, cls: string, onclick: (b: HTMLButtonElement) => void, hidden = false): HTMLButtonElement {
  const b = h("button", { type: "button", class: cls, hidden }, text);
  b.addEventListener("click", () => onclick(b));
  return b;
}

/** One discovery: GIF, genome, seed, source, note, relabel / delete / playground. */
function discoveryCard(ctx: AppContext, d: DiscoveryPublic, labels: string[], run: Run): HTMLElement {
  const note = h("textarea", { class: "note", rows: 2, placeholder: "Add a note…", "aria-label": `Note on discovery ${d.id}` });
  note.value = d.note;
  const saveNote = button("Save note", "subtle", (b) => void run("Could not save the note", () => ctx.api.updateDiscovery(d.id, { note: note.value }), b), true);
  note.addEventListener("input", () => {
    saveNote.hidden = note.value === d.note;
  });
  const relabel = button("Relabel", "subtle", (b) => void (async () => {
    const picked = await pickLabel({ title: `Relabel discovery ${d.id}`, labels, initial: d.label, imageUrl: d.gif_url, withNote: false, confirmText: "Relabel" });
    if (picked) await run("Could not relabel", () => ctx.api.updateDiscovery(d.id, { label: picked.label }), b);
  })());
  const del = button("Delete", "subtle danger-text", (b) => void (async () => {
    const text = `Discovery ${d.id}${d.label ? ` (“${d.label}”)` : ""} will be removed from the taxonomy.`;
    if (await confirmDialog("Delete this discovery?", text)) await run("Could not delete", () => ctx.api.deleteDiscovery(d.id), b);
  })());
  const img = gifImage(d.gif_url, d.label || "unlabelled discovery", 200);
  img.loading = "lazy";
  const q = { genome: genomeParam(d.genome), seed: String(d.seed), agents: String(d.n_agents), steps: String(d.steps), ...(d.label ? { name: d.label } : {}) };
  return h("article", { class: "disc", "data-discovery": String(d.id) },
    img,
    h("div", { class: "disc-body" },
      h("code", { class: "genome" }, formatGenome(d.genome)),
      h("p", { class: "muted small" }, `seed ${d.seed} · ${d.n_agents} agents · ${d.steps} steps`),
      h("p", { class: "small" }, sourceText(d), h("span", { class: "muted" }, ` · ${formatDate(d.created_at)}`)),
      note, saveNote,
      h("div", { class: "disc-actions" }, relabel, del, h("a", { class: "button subtle", href: routePath("playground", null, q) }, "Playground"))));
}

/** A label's section: its discoveries, with rename and merge. */
function labelSection(ctx: AppContext, t: TaxonomyDetail, g: LabelGroup<DiscoveryPublic>, run: Run): HTMLElement {
  const real = g.label !== UNLABELLED;
  const rename = button("Rename", "subtle", (b) => void (async () => {
    const name = (await promptText(`Rename “${g.label}”`, g.label, "Rename"))?.trim();
    if (name && name !== g.label) await run("Could not rename", () => ctx.api.renameLabel(t.id, g.label, name), b);
  })(), !real);
  const merge = button("Merge into…", "subtle", (b) => void (async () => {
    const picked = await pickLabel({ title: `Merge “${g.label}” into`, labels: t.labels.filter((l) => l !== g.label), withNote: false, confirmText: "Merge" });
    if (picked) await run("Could not merge", () => ctx.api.mergeLabels(t.id, [g.label], picked.label), b);
  })(), !real);
  return h("section", { class: "label-group", "data-label": g.label },
    h("div", { class: "group-head" }, h("h2", {}, g.label, h("span", { class: "muted" }, ` ${g.discoveries.length}`)), h("span", { class: "spacer" }), rename, merge),
    h("div", { class: "disc-grid" }, g.discoveries.map((x) => discoveryCard(ctx, x, t.labels, run))));
}

function unusedLabels(ctx: AppContext, t: TaxonomyDetail, empty: string[], run: Run): HTMLElement | null {
  if (!empty.length) return null;
  const chips = empty.map((l) => h("li", { class: "chip" }, l,
    button("×", "chip-x", (b) => void run("Could not delete the label", () => ctx.api.deleteLabel(t.id, l), b))));
  chips.forEach((c, i) => c.lastElementChild?.setAttribute("aria-label", `Delete label ${empty[i]}`));
  return h("details", { class: "panel unused" }, h("summary", {}, `${empty.length} labels without discoveries`), h("ul", { class: "chips" }, chips));
}

class TaxonomyScreen implements View {
  readonly el = h("div", { class: "screen taxonomy" });
  private readonly picker = h("select", { "aria-label": "Taxonomy", id: "taxonomy-select" });
  private readonly content = h("div", { class: "tax-content" }, h("p", { class: "muted" }, "Loading…"));
  private readonly off: () => void;

  constructor(
    private readonly ctx: AppContext,
    private readonly route: Route,
  ) {
    const create = button("New taxonomy", "", (b) => void this.create(b));
    this.picker.addEventListener("change", () => {
      ctx.taxonomies.currentId = Number(this.picker.value);
      ctx.navigate(routePath("taxonomy", Number(this.picker.value)));
    });
    replace(this.el, h("div", { class: "screen-head row" }, h("h1", {}, "Taxonomy"), this.picker, create), this.content);
    if (route.id !== null && ctx.taxonomies.byId(route.id)) ctx.taxonomies.currentId = route.id;
    this.fillPicker();
    this.off = ctx.taxonomies.onChange(() => this.fillPicker());
    void this.load();
  }

  private get id(): number | null {
    return this.route.id ?? this.ctx.taxonomies.currentId;
  }

  private fillPicker(): void {
    replace(this.picker, this.ctx.taxonomies.list.map((t) => h("option", { value: String(t.id), selected: t.id === this.id }, `${t.name} (${t.discovery_count})`)));
  }

  private async create(b: HTMLButtonElement): Promise<void> {
    const name = (await promptText("Name of the new taxonomy", "", "Create"))?.trim();
    if (!name) return;
    const t = await busy([b], this.ctx.notify, "Could not create the taxonomy", () => this.ctx.taxonomies.create(name));
    if (t) this.ctx.navigate(routePath("taxonomy", t.id));
  }

  private async load(): Promise<void> {
    const id = this.id;
    if (id === null) {
      replace(this.content, h("p", { class: "muted" }, "No taxonomy yet: create one."));
      return;
    }
    try {
      // Table I is a summary beside the taxonomy: if it cannot load, the screen still works.
      const table = this.ctx.api.automatedTable().catch((e: unknown) => {
        this.ctx.notify.error(e, "Loading Table I");
        return null;
      });
      const [t, sessions, sweep] = await Promise.all([this.ctx.api.taxonomy(id), this.ctx.api.sessions(), table]);
      this.render(t, sessions, sweep);
    } catch (e) {
      replace(this.content, h("p", { class: "error-text" }, "Could not load the taxonomy."));
      this.ctx.notify.error(e, "Loading the taxonomy");
    }
  }

  /** Run a change with its button disabled; then refresh the taxonomies and this screen. */
  private readonly run: Run = async (doing, work, btn) => {
    const ok = await busy([btn], this.ctx.notify, doing, async () => {
      await work();
      return true;
    });
    if (!ok) return;
    await this.ctx.taxonomies.refresh().catch(() => undefined);
    await this.load();
  };

  private render(t: TaxonomyDetail, sessions: SessionState[], sweep: SweepTablePublic | null): void {
    const groups = groupByLabel(t.discoveries, t.labels);
    const empty = t.labels.filter((l) => !groups.some((g) => g.label === l));
    const used = groups.filter((g) => g.label !== UNLABELLED).length;
    const addLabel = button("Add label", "", (b) => void (async () => {
      const name = (await promptText("New label", "", "Add"))?.trim();
      if (name) await this.run("Could not add the label", () => this.ctx.api.addLabel(t.id, name), b);
    })());
    const head = h("div", { class: "group-head" }, h("h2", {}, "Discoveries per session"), h("span", { class: "spacer" }), h("span", { class: "muted small" }, "distinct labels saved from each session, by mode"));
    const toolbar = h("div", { class: "toolbar" },
      h("span", {}, h("strong", {}, String(t.discoveries.length)), ` ${t.discoveries.length === 1 ? "discovery" : "discoveries"} · ${plural(used, "label")} used of ${t.labels.length}`),
      h("span", { class: "spacer" }),
      addLabel,
      h("a", { class: "button", href: this.ctx.api.exportUrl(t.id, "json"), download: `taxonomy-${t.id}.json` }, "Export JSON"),
      h("a", { class: "button", href: this.ctx.api.exportUrl(t.id, "csv"), download: `taxonomy-${t.id}.csv` }, "Export CSV"));
    const nothing = h("p", { class: "muted panel" }, "Nothing saved yet. Save behaviours from a discovery session or the playground.");
    replace(this.content,
      h("section", { class: "panel" }, head, comparison(sessions, t.id)),
      sweep ? sweepTablePanel(sweep) : null,
      toolbar,
      groups.length ? groups.map((g) => labelSection(this.ctx, t, g, this.run)) : nothing,
      unusedLabels(this.ctx, t, empty, this.run));
  }

  destroy(): void {
    this.off();
  }
}

export function taxonomyView(ctx: AppContext, route: Route): View {
  return new TaxonomyScreen(ctx, route);
}
