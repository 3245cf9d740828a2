// Taxonomy: every discovery grouped by label (GIF, genome, seed, source); relabel, delete, note;
// rename / merge labels; JSON and CSV export; discovery counts per session, side by side.
// One state object (TaxonomyState), one lit-html template.

import { html, nothing, render, type TemplateResult } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import type { DiscoveryPublic, SessionState, TaxonomyDetail } from "../api/client";
import { formatDate, plural, sourceText } from "../lib/format";
import { formatGenome } from "../lib/genome";
import { routePath, screenTitle, type Route, type SessionMode } from "../lib/router";
import { countsByMode, groupByLabel, UNLABELLED, type LabelGroup } from "../lib/taxonomy";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";
import { confirmDialog, promptText } from "../ui/dialogs";
import { robotExport } from "../ui/exports";
import { pickLabel } from "../ui/labelPicker";
import { robustnessPanel } from "../ui/robustness";
import { discoveryShare, taxonomyShare } from "../ui/share";
import { sweepTablePanel } from "../ui/sweepTable";
import { swarmsimLink } from "../ui/swarmsimLink";
import { gif } from "../ui/tile";
import { runLegend } from "../ui/legend";
import { isPaper, summaryLayout, summaryOf } from "../lib/models";

const COMPARED = ["hil-ns", "swarm-chemistry", "hil-rand", "automated", "guided"] as const;

/** Bars of distinct behaviours per session, grouped by mode (the paper's comparison figure). */
function comparison(sessions: readonly SessionState[], taxonomyId: number): TemplateResult {
  const groups = countsByMode([...sessions], taxonomyId, COMPARED);
  const max = Math.max(1, ...groups.flatMap((g) => g.sessions.map((s) => s.count)));
  if (!groups.some((g) => g.sessions.length)) return html`<p class="muted">No sessions save into this taxonomy yet.</p>`;
  const bar = (mode: SessionMode, s: { id: number; seed: number; count: number }) =>
    html`<a class="bar-wrap" href=${routePath(mode, s.id)} title="session ${s.id} (seed ${s.seed}): ${s.count} distinct behaviours">
      <span class="bar-value">${s.count}</span><span class="bar bar-${mode}" style="height:${Math.max(3, (100 * s.count) / max)}%"></span><span class="bar-label">#${s.id}</span></a>`;
  return html`<div class="compare" data-testid="compare">${groups.map(
    (g) => html`<div class="compare-group" aria-label="${screenTitle(g.mode)} sessions">
      <h3 class="sub-small">${screenTitle(g.mode)}<span class="muted">${g.sessions.length ? ` mean ${g.mean.toFixed(1)}` : ""}</span></h3>
      ${g.sessions.length ? html`<div class="bars">${g.sessions.map((x) => bar(g.mode, x))}</div>` : html`<p class="muted small">no sessions</p>`}
    </div>`,
  )}</div>`;
}

type Loaded = { kind: "loading" } | { kind: "none" } | { kind: "failed" } | { kind: "ready"; t: TaxonomyDetail; sessions: readonly SessionState[]; sweep: HTMLElement | null };

interface TaxonomyState {
  loaded: Loaded;
  /** Notes edited and not saved yet: discovery id -> text. */
  notes: ReadonlyMap<number, string>;
  /** The control whose change is in flight (its button waits), or null. */
  acting: string | null;
}

class TaxonomyScreen implements View {
  readonly el = h("div", { class: "screen taxonomy" });
  private state: TaxonomyState = { loaded: { kind: "loading" }, notes: new Map(), acting: null };
  private readonly off: () => void;

  constructor(
    private readonly ctx: AppContext,
    private readonly route: Route,
  ) {
    if (route.id !== null && ctx.taxonomies.byId(route.id)) ctx.taxonomies.currentId = route.id;
    this.off = ctx.taxonomies.onChange(() => this.draw());
    this.draw();
    void this.load();
  }

  private get id(): number | null {
    return this.route.id ?? this.ctx.taxonomies.currentId;
  }

  private update(patch: Partial<TaxonomyState>): void {
    this.state = { ...this.state, ...patch };
    this.draw();
  }

  private draw(): void {
    const pick = (e: Event) => {
      const id = Number((e.currentTarget as HTMLSelectElement).value);
      this.ctx.taxonomies.currentId = id;
      this.ctx.navigate(routePath("taxonomy", id));
    };
    const picker = html`<select aria-label="Taxonomy" id="taxonomy-select" @change=${pick}>
      ${this.ctx.taxonomies.list.map((t) => html`<option value=${String(t.id)} ?selected=${t.id === this.id}>${t.name} (${t.discovery_count})</option>`)}
    </select>`;
    render(
      html`<div class="screen-head row"><h1>Taxonomy</h1>${picker}<button type="button" ?disabled=${this.state.acting === "create"} @click=${() => void this.create()}>New taxonomy</button></div>
        <div class="tax-content">${this.content()}</div>`,
      this.el,
    );
  }

  private content(): TemplateResult {
    const l = this.state.loaded;
    if (l.kind === "loading") return html`<p class="muted">Loading…</p>`;
    if (l.kind === "none") return html`<p class="muted">No taxonomy yet: create one.</p>`;
    if (l.kind === "failed") return html`<p class="error-text">Could not load the taxonomy.</p>`;
    const { t, sessions, sweep } = l;
    const groups = groupByLabel(t.discoveries, t.labels);
    const empty = t.labels.filter((x) => !groups.some((g) => g.label === x));
    const used = groups.filter((g) => g.label !== UNLABELLED).length;
    return html`<section class="panel">
        <div class="group-head"><h2>Discoveries per session</h2><span class="spacer"></span><span class="muted small">distinct labels saved from each session, by mode</span></div>
        ${comparison(sessions, t.id)}
      </section>
      ${sweep ?? nothing}
      <div class="toolbar">
        <span><strong>${t.discoveries.length}</strong> ${t.discoveries.length === 1 ? "discovery" : "discoveries"} · ${plural(used, "label")} used of ${t.labels.length}</span>
        <span class="spacer"></span>
        ${this.button("add-label", "Add label", "", () => this.addLabel(t))}
        <a class="button" href=${this.ctx.api.exportUrl(t.id, "json")} download="taxonomy-${t.id}.json">Export JSON</a>
        <a class="button" href=${this.ctx.api.exportUrl(t.id, "csv")} download="taxonomy-${t.id}.csv">Export CSV</a>
        ${taxonomyShare(this.ctx, t, () => this.load())}
      </div>
      ${groups.length ? groups.map((g) => this.labelSection(t, g)) : html`<p class="muted panel">Nothing saved yet. Save behaviours from a discovery session or the playground.</p>`}
      ${this.unusedLabels(t, empty)}`;
  }

  /** A button that waits while its change (``key``) is in flight. */
  private button(key: string, text: string, cls: string, onclick: () => Promise<void> | void, hidden = false, label?: string): TemplateResult {
    return html`<button type="button" class=${cls} ?hidden=${hidden} ?disabled=${this.state.acting === key} aria-label=${label ?? nothing} @click=${() => void onclick()}>${text}</button>`;
  }

  /** A label's section: its discoveries, with rename and merge. */
  private labelSection(t: TaxonomyDetail, g: LabelGroup<DiscoveryPublic>): TemplateResult {
    const real = g.label !== UNLABELLED;
    const rename = async () => {
      const name = (await promptText(`Rename “${g.label}”`, g.label, "Rename"))?.trim();
      if (name && name !== g.label) await this.run(`rename:${g.label}`, "Could not rename", () => this.ctx.api.renameLabel(t.id, g.label, name));
    };
    const merge = async () => {
      const picked = await pickLabel({ title: `Merge “${g.label}” into`, labels: t.labels.filter((x) => x !== g.label), withNote: false, confirmText: "Merge" });
      if (picked) await this.run(`merge:${g.label}`, "Could not merge", () => this.ctx.api.mergeLabels(t.id, [g.label], picked.label));
    };
    return html`<section class="label-group" data-label=${g.label}>
      <div class="group-head"><h2>${g.label}<span class="muted"> ${g.discoveries.length}</span></h2><span class="spacer"></span>
        ${this.button(`rename:${g.label}`, "Rename", "subtle", rename, !real)}${this.button(`merge:${g.label}`, "Merge into…", "subtle", merge, !real)}</div>
      <div class="disc-grid">${repeat(g.discoveries, (d) => d.id, (d) => this.discoveryCard(d, t.labels))}</div>
    </section>`;
  }

  /** One discovery: GIF, genome, seed, source, note, relabel / delete / playground. */
  private discoveryCard(d: DiscoveryPublic, labels: string[]): TemplateResult {
    const edited = this.state.notes.get(d.id);
    const typed = (e: Event) => {
      const notes = new Map(this.state.notes);
      const text = (e.currentTarget as HTMLTextAreaElement).value;
      if (text === d.note) notes.delete(d.id);
      else notes.set(d.id, text);
      this.update({ notes });
    };
    const saveNote = () => this.run(`note:${d.id}`, "Could not save the note", () => this.ctx.api.updateDiscovery(d.id, { note: edited ?? d.note }));
    const relabel = async () => {
      const picked = await pickLabel({ title: `Relabel discovery ${d.id}`, labels, initial: d.label, imageUrl: d.gif_url, withNote: false, confirmText: "Relabel" });
      if (picked) await this.run(`relabel:${d.id}`, "Could not relabel", () => this.ctx.api.updateDiscovery(d.id, { label: picked.label }));
    };
    const del = async () => {
      const text = `Discovery ${d.id}${d.label ? ` (“${d.label}”)` : ""} will be removed from the taxonomy.`;
      if (await confirmDialog("Delete this discovery?", text)) await this.run(`delete:${d.id}`, "Could not delete", () => this.ctx.api.deleteDiscovery(d.id));
    };
    return html`<article class="disc" data-discovery=${d.id}>
      ${gif(d.gif_url, d.label || "unlabelled discovery", 200, true)}
      <div class="disc-body">
        <code class="genome">${formatGenome(d.genome, summaryLayout(summaryOf(d)))}</code>
        ${runLegend(d)}
        <p class="muted small">${isPaper(summaryOf(d)) ? "" : `model ${summaryOf(d).name} · `}seed ${d.seed} · ${d.n_agents} agents · ${d.steps} steps</p>
        <p class="small">${sourceText(d)}<span class="muted"> · ${formatDate(d.created_at)}</span></p>
        <textarea class="note" rows="2" placeholder="Add a note…" aria-label="Note on discovery ${d.id}" .value=${edited ?? d.note} @input=${typed}></textarea>
        ${this.button(`note:${d.id}`, "Save note", "subtle", saveNote, edited === undefined)}
        <div class="disc-actions">${this.button(`relabel:${d.id}`, "Relabel", "subtle", relabel)}${this.button(`delete:${d.id}`, "Delete", "subtle danger-text", del)}${discoveryShare(this.ctx, d)}${swarmsimLink(d)}</div>
        ${robustnessPanel(d.id)}
        ${robotExport(d.id)}
      </div>
    </article>`;
  }

  private unusedLabels(t: TaxonomyDetail, empty: string[]): TemplateResult | typeof nothing {
    if (!empty.length) return nothing;
    const chip = (l: string) => html`<li class="chip">${l}${this.button(`delete-label:${l}`, "×", "chip-x", () => this.run(`delete-label:${l}`, "Could not delete the label", () => this.ctx.api.deleteLabel(t.id, l)), false, `Delete label ${l}`)}</li>`;
    return html`<details class="panel unused"><summary>${empty.length} labels without discoveries</summary><ul class="chips">${empty.map(chip)}</ul></details>`;
  }

  private async addLabel(t: TaxonomyDetail): Promise<void> {
    const name = (await promptText("New label", "", "Add"))?.trim();
    if (name) await this.run("add-label", "Could not add the label", () => this.ctx.api.addLabel(t.id, name));
  }

  private async create(): Promise<void> {
    const name = (await promptText("Name of the new taxonomy", "", "Create"))?.trim();
    if (!name) return;
    this.update({ acting: "create" });
    try {
      const t = await this.ctx.taxonomies.create(name);
      this.ctx.navigate(routePath("taxonomy", t.id));
    } catch (e) {
      this.ctx.notify.error(e, "Could not create the taxonomy");
    } finally {
      this.update({ acting: null });
    }
  }

  private async load(): Promise<void> {
    const id = this.id;
    if (id === null) return this.update({ loaded: { kind: "none" } });
    try {
      // Table I is a summary beside the taxonomy: if it cannot load, the screen still works.
      const table = this.ctx.api.automatedTable().catch((e: unknown) => {
        this.ctx.notify.error(e, "Loading Table I");
        return null;
      });
      const [t, sessions, sweep] = await Promise.all([this.ctx.api.taxonomy(id), this.ctx.api.sessions(), table]);
      const notes = new Map([...this.state.notes].filter(([k, v]) => t.discoveries.some((d) => d.id === k && d.note !== v)));
      this.update({ loaded: { kind: "ready", t, sessions, sweep: sweep ? sweepTablePanel(sweep) : null }, notes });
    } catch (e) {
      this.update({ loaded: { kind: "failed" } });
      this.ctx.notify.error(e, "Loading the taxonomy");
    }
  }

  /** Run a change with its button waiting; then refresh the taxonomies and this screen. */
  private async run(key: string, doing: string, work: () => Promise<unknown>): Promise<void> {
    this.update({ acting: key });
    try {
      await work();
    } catch (e) {
      this.ctx.notify.error(e, doing);
      return;
    } finally {
      this.update({ acting: null });
    }
    await this.ctx.taxonomies.refresh().catch(() => undefined);
    await this.load();
  }

  destroy(): void {
    this.off();
  }
}

export function taxonomyView(ctx: AppContext, route: Route): View {
  return new TaxonomyScreen(ctx, route);
}
