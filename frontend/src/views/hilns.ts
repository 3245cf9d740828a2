// HIL-NS: novelty search runs ahead; the person sees each generation's 3 most novel behaviours,
// saves the interesting ones with a label and moves to the next generation.

import { html, type TemplateResult } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import { archiveNote, fetchArchive } from "../api/archive";
import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { aheadText, formatNumber, generationText, learningText } from "../lib/format";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import { archivePoints } from "../lib/mapPoints";
import type { Route } from "../lib/router";
import { leaving, NOTHING_SHOWN, refreshed, savedAs, showing, staying, type ShownState } from "../lib/shownState";
import { BehaviourMap, simulatedGif } from "../ui/behaviourMap";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h } from "../ui/dom";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gif, key, waiting } from "../ui/tile";
import { runLegend } from "../ui/legend";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(3, "save", "save that behaviour"),
  { keys: ["n"], action: "next", description: "Next generation" },
  { keys: ["b"], action: "back", description: "previous generation" },
];

const INTRO =
  "Novelty search evolves the swarm controllers; after each generation you see its three most novel behaviours and save the ones worth naming. The search runs ahead of you, so the next generation is usually ready.";

interface NsState extends ShownState {
  /** The generation asked for and not shown yet (computed or loading); the controls wait. */
  waitingFor: number | null;
  /** The server is still computing ``waitingFor``. */
  computing: boolean;
  /** A move (next / back) is in flight. */
  moving: boolean;
}

class HilNsScreen extends SessionScreen<NsState> {
  private readonly bar = shortcutBar(SHORTCUTS);
  readonly map: BehaviourMap;

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "hil-ns", SHORTCUTS, { ...NOTHING_SHOWN, waitingFor: null, computing: false, moving: false });
    this.map = new BehaviourMap({ colourBy: "generation", resolveGif: (p) => simulatedGif(ctx.api, this.link.session!.params)(p), onError: (e) => ctx.notify.error(e, "Playing that swarm") });
  }

  protected body(st: NsState, s: SessionState): TemplateResult {
    const total = s.progress.generations_total ?? null;
    const blocked = st.waitingFor !== null || st.moving;
    const g = st.shown ?? s.generation;
    const learned = learningText(s);
    const wait = st.computing ? html`<span class="spinner"></span> Generation ${s.generation + 1} is being computed; the current behaviours keep playing.` : this.loadText;
    const row = st.shown === null ? (st.computing ? [1, 2, 3].map(() => waiting("computing…")) : []) : repeat(st.tiles, (t) => t.key, (t, i) => this.tile(st, t, i, blocked));
    return html`<div class="ns-layout">
      <div class="ns-main">
        <div class="ns-row" data-testid="ns-tiles" data-generation=${st.shown ?? ""} data-ready=${String(st.ready)}>${row}</div>
        ${this.bar}
      </div>
      <aside class="panel side">
        <h2 class="gen-title" data-testid="generation">${generationText(g, total)}</h2>
        <p class="muted" data-testid="ahead">${aheadText(g, s.progress)} · ${s.progress.simulations_done} simulations done</p>
        <p class="muted learning" data-testid="learning" ?hidden=${!learned}>${learned}</p>
        <div class="side-actions">
          <div class="action-row"><button type="button" class="primary" ?disabled=${blocked || st.shown === null || (total !== null && st.shown + 1 >= total)} @click=${() => void this.go("next")}>Next generation</button>${key("N")}</div>
          <div class="action-row"><button type="button" ?disabled=${blocked || !s.can_back} @click=${() => void this.go("back")}>Previous</button>${key("B")}</div>
        </div>
        <p class="load-info" aria-live="polite">${wait}</p>
        ${this.map.el}
      </aside>
    </div>`;
  }

  private tile(st: NsState, t: Tile, i: number, blocked: boolean): TemplateResult {
    const label = st.saved.get(i);
    return html`<figure class="ns-tile${label ? " saved" : ""}" data-key=${t.key}>
      ${gif(t.gif_url, `Behaviour ${i + 1}`)}
      <figcaption>
        ${runLegend(t, this.link.session)}
        <div class="ns-meta">
          <span class="tile-num">${i + 1}</span>
          <span class="score" title="novelty: mean distance to the k nearest behaviours in the archive">novelty ${formatNumber(t.score ?? null)}</span>
          <span class="spacer"></span>
          ${label ? html`<span class="badge">✓ ${label}</span>` : ""}
        </div>
        <div class="action-row"><button type="button" class="tile-save" ?disabled=${blocked} @click=${() => void this.save(i)}>Save behaviour ${i + 1}</button>${key(String(i + 1))}</div>
      </figcaption>
    </figure>`;
  }

  private async refreshMap(): Promise<void> {
    const s = this.link.session;
    if (!s) return;
    try {
      const [archive, tax] = await Promise.all([fetchArchive(this.ctx.api, this.id), this.ctx.api.taxonomy(s.taxonomy_id)]);
      const mine = tax.discoveries.filter((d) => d.session_id === this.id);
      this.map.setPoints(archivePoints(archive.entries, mine, "generation"), `Behaviour vectors: ${archive.representation}. ${archiveNote(archive)}`.trim());
    } catch (e) {
      this.ctx.notify.error(e, "Loading the behaviour map");
    }
  }

  protected async adopt(s: SessionState): Promise<void> {
    if (s.pending || !s.current) {
      this.supersede();
      this.update((st) => ({ ...st, waitingFor: s.generation, computing: true }));
      this.polling(true);
      return;
    }
    if (s.generation === this.state.shown) {
      this.supersede(); // the same behaviours, maybe fresher suggestions
      this.update((st) => ({ ...refreshed(st, s.generation, s.current!.tiles), waitingFor: null, computing: false }));
      return;
    }
    this.update((st) => ({ ...st, waitingFor: s.generation, computing: false }));
    const saved = this.savedLabels(s, s.generation);
    if (!(await this.preload(s.current.tiles.map((t) => t.gif_url), "behaviours"))) return;
    this.polling(false);
    const labels = await saved;
    this.update((st) => ({ ...showing(st, s.generation, s.current!.tiles, labels), waitingFor: null }));
    this.reportShown(s.generation);
    void this.refreshMap();
  }

  protected onEvent(e: SessionEvent): void {
    // progress and discoveries are merged into the session already; the redraw shows them
    if (e.type === "generation-ready") {
      if (this.state.waitingFor === e.generation && this.state.shown !== e.generation) void this.link.reload();
      else void this.refreshMap();
    }
  }

  private async go(kind: "next" | "back"): Promise<void> {
    if (this.state.waitingFor !== null || this.state.moving || this.state.shown === null) return;
    this.update((st) => ({ ...leaving(st), moving: true }));
    try {
      const s = kind === "next" ? await this.ctx.api.next(this.id) : await this.ctx.api.back(this.id);
      this.update((st) => ({ ...st, moving: false }));
      this.link.apply(s);
    } catch (e) {
      this.ctx.notify.error(e, kind === "next" ? "Could not move to the next generation" : "Could not go back");
      this.update((st) => ({ ...staying(st), moving: false }));
    }
  }

  private async save(i: number): Promise<void> {
    const { shown, tiles, waitingFor } = this.state;
    if (shown === null || !tiles[i] || waitingFor !== null) return;
    const label = await this.link.saveTile(shown, i, `Save behaviour ${i + 1}`, tiles[i].gif_url, tiles[i].suggestions);
    if (label && this.state.shown === shown) {
      this.update((st) => savedAs(st, shown, i, label));
      void this.refreshMap();
    }
  }

  protected onShortcut(action: string): void {
    const [name, arg] = parseAction(action);
    if (name === "save" && arg !== null) void this.save(arg);
    else if (name === "next" || name === "back") void this.go(name);
  }
}

export function hilNsView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "hil-ns", INTRO)) };
  return new HilNsScreen(ctx, route.id).start();
}
