// Automated: an archive is built and clustered on the server; the person labels the k
// cluster representatives one by one. The distinct-behaviour count is the paper's Table I figure.

import { html, nothing, type TemplateResult } from "lit-html";
import { archiveNote, fetchArchive } from "../api/archive";
import type { SessionState } from "../api/client";
import type { SessionEvent } from "../api/events";
import { buildingText, focus, labelledFocus, NO_CLUSTERS, reclustered, step, type ClusterState } from "../lib/clusterState";
import { formatNumber } from "../lib/format";
import type { Shortcut } from "../lib/keys";
import { archivePoints } from "../lib/mapPoints";
import type { Route } from "../lib/router";
import { refreshed, showing } from "../lib/shownState";
import { BehaviourMap, simulatedGif } from "../ui/behaviourMap";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h } from "../ui/dom";
import { preloadAll } from "../ui/images";
import { pickLabel } from "../ui/labelPicker";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gif, key } from "../ui/tile";
import { runLegend } from "../ui/legend";

const SHORTCUTS: Shortcut[] = [
  { keys: ["Enter", "l"], action: "label", description: "label this cluster" },
  { keys: ["ArrowRight", "j"], action: "next", hint: "→", description: "next cluster" },
  { keys: ["ArrowLeft", "k"], action: "prev", hint: "←", description: "previous cluster" },
];

const INTRO =
  "A novelty-search (or random) archive is clustered into k groups; you label each cluster's representative. The number of distinct labels is the method's discovery count.";

class AutomatedScreen extends SessionScreen<ClusterState> {
  private readonly bar = shortcutBar(SHORTCUTS);
  readonly map: BehaviourMap;

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "automated", SHORTCUTS, NO_CLUSTERS);
    this.map = new BehaviourMap({ colourBy: "cluster", resolveGif: (p) => simulatedGif(ctx.api, this.link.session!.params)(p), onError: (e) => ctx.notify.error(e, "Playing that swarm") });
  }

  protected body(st: ClusterState, s: SessionState): TemplateResult {
    if (s.status === "failed" && !s.current) {
      return html`<div class="auto-body"><section class="panel"><h2 class="sub">This session stopped</h2><p class="muted">Retry it above to continue building its archive.</p></section></div>`;
    }
    if (!s.current) return html`<div class="auto-body">${this.building(s)}</div>`;
    if (!st.started) return html`<div class="auto-body"><p class="muted">Loading the representatives…</p></div>`;
    return html`<div class="auto-body"><div class="auto-layout">
      <section class="panel">${this.focused(st, s)}${this.strip(st)}${this.bar}</section>
      ${this.map.el}
    </div></div>`;
  }

  private building(s: SessionState): TemplateResult {
    const p = s.progress;
    const samples = Number(s.params.samples ?? 0);
    return html`<div class="panel auto-progress">
      <h2 class="sub">${buildingText(s)}</h2>
      <progress max=${samples || 1} .value=${p.simulations_done} aria-label="Archive progress"></progress>
      <p class="muted">Block ${p.generations_done} of ${p.generations_total ?? "?"}. You can leave this screen; the session keeps running.</p>
    </div>`;
  }

  private focused(st: ClusterState, s: SessionState): TemplateResult | typeof nothing {
    const t = st.tiles[st.index];
    if (!t) return nothing;
    const i = st.index;
    const label = st.saved.get(i);
    return html`<div class="auto-focus">
      ${gif(t.gif_url, `Representative of cluster ${i + 1}`, 360)}
      <div class="auto-info">
        <h2 class="sub" data-testid="cluster-title">Cluster ${i + 1} of ${st.tiles.length}</h2>
        ${runLegend(t, s, false)}
        <p class="muted">${formatNumber(t.score ?? null, 0)} behaviours in this cluster; this is its representative.</p>
        ${label ? html`<p><span class="badge">✓ ${label}</span></p>` : html`<p class="muted">Not labelled yet.</p>`}
        <div class="action-row"><button type="button" class="primary" @click=${() => void this.labelCurrent()}>${label ? `Relabel cluster ${i + 1}` : `Label cluster ${i + 1}`}</button>${key("Enter")}</div>
        <div class="action-row">
          <button type="button" ?disabled=${i === 0} @click=${() => this.move(-1)}>Previous</button>${key("←")}
          <button type="button" ?disabled=${i + 1 >= st.tiles.length} @click=${() => this.move(1)}>Next</button>${key("→")}
        </div>
        ${this.learning(st, s)}
      </div>
    </div>`;
  }

  private strip(st: ClusterState): TemplateResult {
    const thumbs = st.tiles.map((r, i) => {
      const done = st.saved.has(i);
      const name = `Cluster ${i + 1}${done ? `: ${st.saved.get(i)}` : ""}`;
      return html`<button type="button" class="thumb${i === st.index ? " current" : ""}${done ? " done" : ""}" aria-label=${name} @click=${() => this.jump(i)}>
        <img src=${r.png_url} alt="" loading="lazy" width="64" height="64" /><span>${i + 1}</span>
      </button>`;
    });
    return html`<div class="auto-strip" aria-label="Cluster representatives">${thumbs}</div>`;
  }

  /** learn_from_labels: which metric the representatives came from, and Re-cluster. */
  private learning(st: ClusterState, s: SessionState): TemplateResult | typeof nothing {
    const l = s.learning;
    if (!l) return nothing;
    const text = l.metric === "nca" ? `Clustered in a metric learned from ${l.labels} labels (${l.discoveries} discoveries).` : "Clustered in the representation as it is; label 2 behaviours with each of 2 labels to learn a metric.";
    return html`<div class="learning" data-testid="learning"><p class="muted">${text}</p>
      <button type="button" data-testid="recluster" ?disabled=${st.reclustering} @click=${() => void this.recluster()}>Re-cluster with my labels</button></div>`;
  }

  private async recluster(): Promise<void> {
    this.update((st) => ({ ...st, reclustering: true }));
    try {
      const s = await this.ctx.api.recluster(this.id);
      this.update(reclustered);
      this.link.apply(s);
    } catch (e) {
      this.ctx.notify.error(e, "Could not re-cluster");
      this.update((st) => ({ ...st, reclustering: false }));
    }
  }

  /** The labels saved for the representatives, and the clustered archive on the map. */
  private async refreshLabels(s: SessionState): Promise<Map<number, string>> {
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id);
    const mine = tax.discoveries.filter((d) => d.session_id === this.id && d.generation === s.generation && d.tile !== null);
    const archive = await fetchArchive(this.ctx.api, this.id);
    this.map.setPoints(archivePoints(archive.entries, mine, "cluster"), `Behaviour vectors: ${archive.representation}. ${archiveNote(archive)}`.trim());
    return new Map(mine.map((d) => [d.tile as number, d.label]));
  }

  protected async adopt(s: SessionState): Promise<void> {
    if (!s.current) {
      this.polling(s.status !== "failed", 4000);
      return;
    }
    this.polling(false);
    const reps = s.current.tiles;
    if (!this.state.started) {
      await preloadAll(reps.slice(0, 3).map((t) => t.gif_url), 15000);
      this.update((st) => ({ ...st, started: true }));
    }
    const labels = await this.refreshLabels(s).catch((e: unknown) => {
      this.ctx.notify.error(e, "Loading labels");
      return this.state.saved;
    });
    this.update((st) => (st.shown === s.generation && st.tiles.length ? { ...refreshed(st, s.generation, reps), saved: labels } : { ...showing(st, s.generation, reps, labels), index: Math.min(st.index, reps.length - 1), reclustering: false }));
    this.reportShown(s.generation);
    this.preloadNext();
  }

  private preloadNext(): void {
    const next = this.state.tiles[this.state.index + 1];
    if (next) void preloadAll([next.gif_url]);
  }

  private jump(i: number): void {
    this.update((st) => focus(st, i));
    this.preloadNext();
  }

  private move(d: number): void {
    this.update((st) => step(st, d));
    this.preloadNext();
  }

  /** Relabel a representative already saved (rather than saving it twice). */
  private async relabel(existing: string): Promise<void> {
    const s = this.link.session!;
    const { index, tiles } = this.state;
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id);
    const disc = tax.discoveries.find((d) => d.session_id === this.id && d.tile === index);
    const picked = await pickLabel({ title: `Relabel cluster ${index + 1}`, labels: tax.labels, initial: existing, imageUrl: tiles[index].gif_url, withNote: false });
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
    const { index, tiles, saved } = this.state;
    const t = tiles[index];
    if (!t || !this.link.session) return;
    const existing = saved.get(index);
    if (existing !== undefined) return this.relabel(existing);
    const page = this.link.session.generation;
    const label = await this.link.saveTile(page, index, `Label cluster ${index + 1}`, t.gif_url, t.suggestions);
    if (!label || this.state.index !== index) return;
    this.update((st) => labelledFocus(st, label));
    this.preloadNext();
  }

  protected onEvent(e: SessionEvent): void {
    // progress is merged into the session already (the building panel redraws from it)
    if (e.type === "generation-ready") void this.link.reload();
  }

  protected onShortcut(action: string): void {
    if (!this.state.tiles.length) return;
    if (action === "label") void this.labelCurrent();
    else if (action === "next") this.move(1);
    else if (action === "prev") this.move(-1);
  }
}

export function automatedView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "automated", INTRO)) };
  return new AutomatedScreen(ctx, route.id).start();
}
