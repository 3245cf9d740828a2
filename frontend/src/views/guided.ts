// Guided: rounds of 8 animated tiles chosen from a pool explored in the background, each with
// the reason it is shown (a badge; the sentence on hover and on keyboard focus). Keyboard
// first as Swarm Chemistry: 1-8 select, S save, M more like this, N something else, B back.

import { html, nothing, type TemplateResult } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { choosing, exploredFraction, exploredText, guidedControls, NO_GUIDED, needsSelection, roundTitle, selected, selectionText, showingRound, tileReason, type GuidedState } from "../lib/guidedState";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import type { Route } from "../lib/router";
import { leaving, loadingNext, refreshed, savedAs, staying, suggestionsArrived } from "../lib/shownState";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h } from "../ui/dom";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gif, key, waiting } from "../ui/tile";
import { runLegend } from "../ui/legend";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(8, "select", "select / deselect a swarm"),
  { keys: ["s"], action: "save", description: "save the selected swarm" },
  { keys: ["m"], action: "more", description: "more like this" },
  { keys: ["n"], action: "next", description: "something else" },
  { keys: ["b"], action: "back", description: "previous round" },
];

const INTRO =
  'While you look, Guided explores thousands of swarms in the background and shows you eight typical ones from regions you have not seen, each saying why it is shown. Save what you recognise (save a dull one as "Random" and you will see fewer like it), ask for more like a swarm, or for something else.';

type Move = "more" | "next" | "back";
const FAILED: Record<Move, string> = { more: "Could not ask for more like this", next: "Could not show something else", back: "Could not go back" };

class GuidedScreen extends SessionScreen<GuidedState> {
  private readonly bar = shortcutBar(SHORTCUTS);

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "guided", SHORTCUTS, NO_GUIDED);
  }

  protected body(st: GuidedState, s: SessionState): TemplateResult {
    const can = guidedControls(st, s);
    const blocked = st.loading || st.acting;
    const grid = st.shown === null ? Array.from({ length: 8 }, () => html`<div class="tile">${waiting("Exploring…")}</div>`) : repeat(st.tiles, (t) => t.key, (t, i) => this.tile(st, t, i, blocked));
    return html`<div class="chem-layout">
      <div class="chem-main">
        <div class="chem-grid" aria-label="Swarms of this round" data-testid="guided-grid" data-round=${st.shown ?? ""} data-ready=${String(st.ready && st.waitingFor === null)}>${grid}</div>
        ${this.bar}
      </div>
      <aside class="panel side">
        <h2 class="gen-title" data-testid="round">${roundTitle(st, s)}</h2>
        <p class="muted" data-testid="explored">${exploredText(s)}</p>
        <progress max="1" .value=${exploredFraction(s)} aria-label="Swarms explored in the background"></progress>
        <p class="muted">${st.shown === null ? "" : selectionText(st)}</p>
        <p class="message${st.message ? " visible" : ""}" role="alert" aria-live="assertive">${st.message}</p>
        <div class="side-actions">
          <div class="action-row"><button type="button" ?disabled=${!can.save} @click=${() => void this.save()}>Save</button>${key("S")}</div>
          <div class="action-row"><button type="button" class="primary" ?disabled=${!can.more} @click=${() => void this.move("more")}>More like this</button>${key("M")}</div>
          <div class="action-row"><button type="button" class="primary" ?disabled=${!can.next} @click=${() => void this.move("next")}>Something else</button>${key("N")}</div>
          <div class="action-row"><button type="button" ?disabled=${!can.back} @click=${() => void this.move("back")}>Previous round</button>${key("B")}</div>
        </div>
        <p class="load-info muted" aria-live="polite">${this.loadText}</p>
        <p class="muted small">Hover over or focus a swarm to read why it is shown.</p>
      </aside>
    </div>`;
  }

  private tile(st: GuidedState, t: Tile, i: number, blocked: boolean): TemplateResult {
    const why = tileReason(t);
    const label = st.saved.get(i);
    const detailId = `guided-why-${i}`;
    return html`<div class="tile guided-tile${label ? " saved" : ""}" data-key=${t.key} data-reason=${why.reason}>
      <button type="button" class="tile-select" aria-pressed=${String(st.selected === i)} aria-label="Select swarm ${i + 1}" aria-describedby=${why.detail ? detailId : nothing} title=${why.detail || nothing} data-tile=${i} ?disabled=${blocked} @click=${() => this.select(i)}>
        ${gif(t.gif_url, `Swarm ${i + 1}`)}<span class="tile-num" aria-hidden="true">${i + 1}</span>
      </button>
      ${runLegend(t, this.link.session)}
      ${why.detail ? html`<p class="reason-detail" id=${detailId} data-testid="reason-detail">${why.detail}</p>` : nothing}
      <div class="tile-foot">
        ${why.badge ? html`<span class="reason reason-${why.reason}" data-testid="reason" title=${why.detail}>${why.badge}</span>` : nothing}
        ${label ? html`<span class="badge">✓ ${label}</span>` : nothing}
        <button type="button" class="tile-save subtle" aria-label="Save swarm ${i + 1}" ?disabled=${blocked} @click=${() => void this.save(i)}>Save</button>
      </div>
    </div>`;
  }

  /** Show a session state: a round being chosen waits (polling); a new round's 8 GIFs are
   *  preloaded while the shown ones keep playing, then swapped in. */
  protected async adopt(s: SessionState): Promise<void> {
    if (s.pending || !s.current) {
      this.supersede();
      this.update((st) => choosing(st, s.generation));
      this.polling(true);
      return;
    }
    if (s.generation === this.state.shown) {
      this.supersede(); // the same round: fresher suggestions
      this.update((st) => ({ ...refreshed(st, s.generation, s.current!.tiles), waitingFor: null }));
      this.polling(false);
      return;
    }
    this.update((st) => ({ ...loadingNext(st), waitingFor: null }));
    const tiles = s.current.tiles;
    const saved = this.savedLabels(s, s.generation);
    if (!(await this.preload(tiles.map((t) => t.gif_url), "animations"))) return;
    this.polling(false);
    const labels = await saved;
    this.update((st) => showingRound(st, s.generation, tiles, labels));
    this.reportShown(s.generation);
  }

  private select(i: number): void {
    const st = this.state;
    if (st.shown === null || st.loading || st.acting) return;
    const next = selected(st, i);
    if (next.selected !== st.selected) {
      if (st.selected !== null) this.reportSelection(st.shown, st.selected, false);
      if (next.selected !== null) this.reportSelection(st.shown, next.selected, true);
    }
    this.update(() => next);
  }

  /** Save tile ``tile`` (default: the selected one) with a label from the picker. */
  private async save(tile?: number): Promise<void> {
    const st = this.state;
    if (st.shown === null || st.loading) return;
    const refused = tile === undefined ? needsSelection(st, "save") : null;
    if (refused) return this.update(() => refused);
    const i = tile ?? (st.selected as number);
    const t = st.tiles[i];
    if (!t) return;
    const shown = st.shown;
    const label = await this.link.saveTile(shown, i, `Save swarm ${i + 1}`, t.gif_url, t.suggestions);
    if (label) this.update((x) => savedAs(x, shown, i, label));
  }

  /** More like this (on the selected tile), something else, or back; the answer is adopted. */
  private async move(kind: Move): Promise<void> {
    const st = this.state;
    const s = this.link.session;
    if (!s || st.shown === null) return;
    const refused = kind === "more" ? needsSelection(st, "more") : null;
    if (refused) return this.update(() => refused);
    const can = guidedControls(st, s);
    if (!can[kind]) return;
    const tile = st.selected as number;
    const api = this.ctx.api;
    this.update((x) => ({ ...leaving(x), acting: true, message: "" }));
    try {
      const next = await (kind === "more" ? api.more(this.id, tile) : kind === "next" ? api.next(this.id) : api.back(this.id));
      this.update((x) => ({ ...x, acting: false }));
      this.link.apply(next);
    } catch (e) {
      this.ctx.notify.error(e, FAILED[kind]);
      this.update((x) => ({ ...staying(x), acting: false }));
    }
  }

  protected onEvent(e: SessionEvent): void {
    if (e.type === "suggestions-ready") this.update((st) => suggestionsArrived(st, e.generation, e.tiles));
    // The round being chosen is ready (or another tab moved the session): catch up.
    if (e.type === "generation-ready" && e.generation !== this.state.shown && !this.state.loading) void this.link.reload();
  }

  protected onShortcut(action: string): void {
    const [name, arg] = parseAction(action);
    if (name === "select" && arg !== null) this.select(arg);
    else if (name === "save") void this.save();
    else if (name === "more" || name === "next" || name === "back") void this.move(name);
  }
}

export function guidedView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "guided", INTRO)) };
  return new GuidedScreen(ctx, route.id).start();
}
