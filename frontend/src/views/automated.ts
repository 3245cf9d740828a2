// Automated: an archive is built and clustered on the server; the person labels the k
// cluster representatives one by one. The distinct-behaviour count is the paper's Table I figure.

import { archiveNote, fetchArchive } from "../api/archive";
import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { formatNumber } from "../lib/format";
import type { Shortcut } from "../lib/keys";
import { archivePoints } from "../lib/mapPoints";
import type { Route } from "../lib/router";
import { BehaviourMap, simulatedGif } from "../ui/behaviourMap";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h, kbd, replace } from "../ui/dom";
import { busy } from "../ui/notify";
import { preloadAll } from "../ui/images";
import { pickLabel } from "../ui/labelPicker";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gifImage } from "../ui/tile";

const SHORTCUTS: Shortcut[] = [
  { keys: ["Enter", "l"], action: "label", description: "label this cluster" },
  { keys: ["ArrowRight", "j"], action: "next", hint: "→", description: "next cluster" },
  { keys: ["ArrowLeft", "k"], action: "prev", hint: "←", description: "previous cluster" },
];

const INTRO =
  "A novelty-search (or random) archive is clustered into k groups; you label each cluster's representative. The number of distinct labels is the method's discovery count.";

class AutomatedScreen extends SessionScreen {
  private reps: Tile[] = [];
  private labels = new Map<number, string>();
  private index = 0;
  private readonly progress = h("div", { class: "panel auto-progress" });
  private readonly focus = h("div", { class: "auto-focus" });
  private readonly strip = h("div", { class: "auto-strip", "aria-label": "Cluster representatives" });
  private readonly holder = h("div", { class: "auto-body" });
  readonly map: BehaviourMap;

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "automated", SHORTCUTS);
    this.map = new BehaviourMap({ colourBy: "cluster", resolveGif: (p) => simulatedGif(ctx.api, this.link.session!.params)(p), onError: (e) => ctx.notify.error(e, "Playing that swarm") });
  }

  protected body(): HTMLElement {
    return this.holder;
  }

  private showProgress(s: SessionState): void {
    const p = s.progress;
    const samples = Number(s.params.samples ?? 0);
    const phase = p.phase === "clustering" ? `Clustering ${samples} behaviours into k = ${s.params.k} with ${s.params.clustering}…` : `Simulating the archive: ${p.simulations_done} of ${samples} swarms`;
    replace(
      this.progress,
      h("h2", { class: "sub" }, phase),
      h("progress", { max: samples || 1, value: p.simulations_done, "aria-label": "Archive progress" }),
      h("p", { class: "muted" }, `Block ${p.generations_done} of ${p.generations_total ?? "?"}. You can leave this screen; the session keeps running.`),
    );
  }

  private info(t: Tile): HTMLElement {
    const i = this.index;
    const label = this.labels.get(i);
    const labelBtn = h("button", { type: "button", class: "primary", onclick: () => void this.labelCurrent() }, label ? `Relabel cluster ${i + 1}` : `Label cluster ${i + 1}`);
    return h("div", { class: "auto-info" },
      h("h2", { class: "sub", "data-testid": "cluster-title" }, `Cluster ${i + 1} of ${this.reps.length}`),
      h("p", { class: "muted" }, `${formatNumber(t.score ?? null, 0)} behaviours in this cluster; this is its representative.`),
      label ? h("p", {}, h("span", { class: "badge" }, `✓ ${label}`)) : h("p", { class: "muted" }, "Not labelled yet."),
      h("div", { class: "action-row" }, labelBtn, kbd("Enter")),
      h("div", { class: "action-row" },
        h("button", { type: "button", disabled: i === 0, onclick: () => this.move(-1) }, "Previous"), kbd("←"),
        h("button", { type: "button", disabled: i + 1 >= this.reps.length, onclick: () => this.move(1) }, "Next"), kbd("→")),
      this.learningPanel());
  }

  /** learn_from_labels: which metric the representatives came from, and Re-cluster. */
  private learningPanel(): HTMLElement | null {
    const s = this.link.session;
    if (!s?.learning) return null;
    const l = s.learning;
    const text = l.metric === "nca" ? `Clustered in a metric learned from ${l.labels} labels (${l.discoveries} discoveries).` : "Clustered in the representation as it is; label 2 behaviours with each of 2 labels to learn a metric.";
    const btn = h("button", { type: "button", "data-testid": "recluster", onclick: () => void this.recluster(btn) }, "Re-cluster with my labels");
    return h("div", { class: "learning", "data-testid": "learning" }, h("p", { class: "muted" }, text), btn);
  }

  private async recluster(btn: HTMLButtonElement): Promise<void> {
    const s = await busy([btn], this.ctx.notify, "Could not re-cluster", () => this.ctx.api.recluster(this.id));
    if (!s) return;
    this.index = 0;
    this.reps = [];
    this.link.apply(s);
  }

  private renderFocus(): void {
    const t = this.reps[this.index];
    if (!t) return;
    replace(this.focus, gifImage(t.gif_url, `Representative of cluster ${this.index + 1}`, 360), this.info(t));
    const thumbs = this.reps.map((r, i) => {
      const cls = `thumb${i === this.index ? " current" : ""}${this.labels.has(i) ? " done" : ""}`;
      const name = `Cluster ${i + 1}${this.labels.has(i) ? `: ${this.labels.get(i)}` : ""}`;
      return h("button", { type: "button", class: cls, "aria-label": name, onclick: () => this.jump(i) },
        h("img", { src: r.png_url, alt: "", loading: "lazy", width: 64, height: 64 }), h("span", {}, String(i + 1)));
    });
    replace(this.strip, thumbs);
    this.updateCount();
  }

  private async refreshLabels(s: SessionState): Promise<void> {
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id);
    const mine = tax.discoveries.filter((d) => d.session_id === this.id && d.generation === s.generation && d.tile !== null);
    this.labels = new Map(mine.map((d) => [d.tile as number, d.label]));
    const archive = await fetchArchive(this.ctx.api, this.id);
    this.map.setPoints(archivePoints(archive.entries, mine, "cluster"), `Behaviour vectors: ${archive.representation}. ${archiveNote(archive)}`.trim());
  }

  protected async adopt(s: SessionState): Promise<void> {
    if (s.status === "failed" && !s.current) {
      replace(this.holder, h("section", { class: "panel" }, h("h2", { class: "sub" }, "This session stopped"), h("p", { class: "muted" }, "Retry it above to continue building its archive.")));
      return;
    }
    if (!s.current) {
      this.showProgress(s);
      replace(this.holder, this.progress);
      this.polling(true, 4000);
      return;
    }
    this.polling(false);
    const first = this.reps.length === 0;
    this.reps = s.current.tiles;
    if (first) {
      replace(this.holder, h("p", { class: "muted" }, "Loading the representatives…"));
      await preloadAll(this.reps.slice(0, 3).map((t) => t.gif_url), 15000);
      replace(this.holder, h("div", { class: "auto-layout" }, h("section", { class: "panel" }, this.focus, this.strip, shortcutBar(SHORTCUTS)), this.map.el));
    }
    await this.refreshLabels(s).catch((e) => this.ctx.notify.error(e, "Loading labels"));
    this.renderFocus();
    this.reportShown(s.generation);
    this.preloadNext();
  }

  private preloadNext(): void {
    const next = this.reps[this.index + 1];
    if (next) void preloadAll([next.gif_url]);
  }

  private jump(i: number): void {
    this.index = i;
    this.renderFocus();
    this.preloadNext();
  }

  private move(d: number): void {
    const j = Math.min(this.reps.length - 1, Math.max(0, this.index + d));
    if (j !== this.index) this.jump(j);
  }

  /** Relabel a representative already saved (rather than saving it twice). */
  private async relabel(existing: string): Promise<void> {
    const s = this.link.session!;
    const t = this.reps[this.index];
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id);
    const disc = tax.discoveries.find((d) => d.session_id === this.id && d.tile === this.index);
    const picked = await pickLabel({ title: `Relabel cluster ${this.index + 1}`, labels: tax.labels, initial: existing, imageUrl: t.gif_url, withNote: false });
    if (!picked || !disc) return;
    try {
      await this.ctx.api.updateDiscovery(disc.id, { label: picked.label });
    } catch (e) {
      this.ctx.notify.error(e, "Could not relabel");
      return;
    }
    await this.link.reload();
  }

  private async labelCurrent(): Promise<void> {
    const t = this.reps[this.index];
    if (!t || !this.link.session) return;
    const existing = this.labels.get(this.index);
    if (existing !== undefined) return this.relabel(existing);
    const page = this.link.session?.generation ?? 0;
    const label = await this.link.saveTile(page, this.index, `Label cluster ${this.index + 1}`, t.gif_url, t.suggestions);
    if (!label) return;
    this.labels.set(this.index, label);
    const nextOpen = this.reps.findIndex((_, i) => i > this.index && !this.labels.has(i));
    this.jump(nextOpen >= 0 ? nextOpen : this.index);
  }

  protected onEvent(e: SessionEvent): void {
    const s = this.link.session;
    if (!s) return;
    if (e.type === "progress" && !s.current) {
      const { generations_done, generations_total, simulations_done, phase } = e;
      s.progress = { generations_done, generations_total, simulations_done, phase };
      this.showProgress(s);
    } else if (e.type === "generation-ready") void this.link.reload();
  }

  protected onShortcut(action: string): void {
    if (!this.reps.length) return;
    if (action === "label") void this.labelCurrent();
    else if (action === "next") this.move(1);
    else if (action === "prev") this.move(-1);
  }
}

export function automatedView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "automated", INTRO)) };
  return new AutomatedScreen(ctx, route.id).start();
}
