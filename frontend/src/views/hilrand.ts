// HIL-Rand: the paper's 150 uniform random swarms, 8 to a page; save the interesting ones.

import { html, type TemplateResult } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import type { SessionState } from "../api/client";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import type { Route } from "../lib/router";
import { leaving, loadingNext, NOTHING_SHOWN, refreshed, savedAs, showing, staying, type ShownState } from "../lib/shownState";
import { pageStatus } from "../lib/pages";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h } from "../ui/dom";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gif, key } from "../ui/tile";
import { runLegend } from "../ui/legend";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(8, "save", "save that swarm"),
  { keys: ["n"], action: "next", description: "next page" },
  { keys: ["b"], action: "back", description: "previous page" },
];

const INTRO = "The paper's baseline: 150 swarms drawn uniformly from the genome domain, eight to a page. Save and label every behaviour you recognise.";

interface RandState extends ShownState {
  /** A move (next / back) is in flight. */
  moving: boolean;
}

class HilRandScreen extends SessionScreen<RandState> {
  private readonly bar = shortcutBar(SHORTCUTS);

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "hil-rand", SHORTCUTS, { ...NOTHING_SHOWN, moving: false });
  }

  protected body(st: RandState, s: SessionState): TemplateResult {
    const p = pageStatus(st, s);
    const blocked = st.loading || st.moving;
    const base = (st.shown ?? 0) * p.pageSize;
    const tile = (t: RandState["tiles"][number], i: number) => {
      const label = st.saved.get(i);
      return html`<div class="tile${label ? " saved" : ""}" data-key=${t.key}>
        <div class="tile-frame">${gif(t.gif_url, `Swarm ${base + i + 1}`)}<span class="tile-num" aria-hidden="true">${i + 1}</span></div>
        ${runLegend(t, s)}
        <div class="tile-foot">
          ${label ? html`<span class="badge">✓ ${label}</span>` : html`<span class="muted small">#${base + i + 1}</span>`}
          <button type="button" class="tile-save subtle" aria-label="Save swarm ${i + 1}" @click=${() => void this.save(i)}>Save</button>
        </div>
      </div>`;
    };
    const grid = st.shown === null ? [] : repeat(st.tiles, (t) => t.key, tile);
    return html`<div class="chem-layout">
      <div class="chem-main">
        <div class="chem-grid" data-testid="rand-grid" data-page=${st.shown ?? ""} data-ready=${String(st.ready)}>${grid}</div>
        ${this.bar}
      </div>
      <aside class="panel side">
        <h2 class="gen-title" data-testid="page">${st.shown === null ? "" : p.title}</h2>
        <p class="muted">${st.shown === null ? "" : p.range}</p>
        <progress max="1" .value=${p.fraction} aria-label="Progress through the swarms"></progress>
        <div class="side-actions">
          <div class="action-row"><button type="button" class="primary" ?disabled=${blocked || !p.canNext} @click=${() => void this.go("next")}>Next page</button>${key("N")}</div>
          <div class="action-row"><button type="button" ?disabled=${blocked || !p.canBack} @click=${() => void this.go("back")}>Previous page</button>${key("B")}</div>
        </div>
        <p class="load-info muted" aria-live="polite">${this.loadText}</p>
      </aside>
    </div>`;
  }

  protected async adopt(s: SessionState): Promise<void> {
    if (!s.current || s.generation === this.state.shown) {
      this.supersede();
      this.update((st) => refreshed(st, s.generation, s.current?.tiles ?? null));
      return;
    }
    this.update(loadingNext);
    const saved = this.savedLabels(s, s.generation);
    if (!(await this.preload(s.current.tiles.map((t) => t.gif_url), "swarms"))) return;
    const labels = await saved;
    this.update((st) => showing(st, s.generation, s.current!.tiles, labels));
    this.reportShown(s.generation);
  }

  private async go(kind: "next" | "back"): Promise<void> {
    if (this.state.loading || this.state.moving || this.state.shown === null) return;
    this.update((st) => ({ ...leaving(st), moving: true }));
    try {
      const s = kind === "next" ? await this.ctx.api.next(this.id) : await this.ctx.api.back(this.id);
      this.update((st) => ({ ...st, moving: false }));
      this.link.apply(s);
    } catch (e) {
      this.ctx.notify.error(e, kind === "next" ? "Could not show the next page" : "Could not go back");
      this.update((st) => ({ ...staying(st), moving: false }));
    }
  }

  private async save(i: number): Promise<void> {
    const { shown, tiles, loading } = this.state;
    if (shown === null || !tiles[i] || loading) return;
    const label = await this.link.saveTile(shown, i, `Save swarm ${i + 1}`, tiles[i].gif_url, tiles[i].suggestions);
    if (label) this.update((st) => savedAs(st, shown, i, label));
  }

  protected onShortcut(action: string): void {
    const [name, arg] = parseAction(action);
    if (name === "save" && arg !== null) void this.save(arg);
    else if (name === "next" || name === "back") void this.go(name);
  }
}

export function hilRandView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "hil-rand", INTRO)) };
  return new HilRandScreen(ctx, route.id).start();
}
