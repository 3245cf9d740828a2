// Swarm Chemistry: 8 animated tiles (4 x 2); select 1 or 2 and Advance, or Back, or Skip; the
// server's tree of generations, where clicking any node shows that generation again.

import { html, nothing, type TemplateResult } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { advanceRefused, NO_CHEMISTRY, selectionText, showingNode, toggled, type ChemistryState } from "../lib/chemistryState";
import { describeNode, HistoryTree } from "../lib/history";
import { canAdvance } from "../lib/selection";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import type { Route } from "../lib/router";
import { leaving, loadingNext, refreshed, staying, suggestionsArrived } from "../lib/shownState";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h } from "../ui/dom";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gif, key } from "../ui/tile";
import { runLegend } from "../ui/legend";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(8, "toggle", "select / deselect a swarm"),
  { keys: ["Enter"], action: "advance", description: "Advance" },
  { keys: ["b"], action: "back", description: "Back" },
  { keys: ["k"], action: "skip", description: "Skip" },
];

const INTRO =
  "Eight swarms at a time. Pick one or two you find interesting and Advance: one is mutated, two are bred. Back returns to the previous generation exactly; Skip shows eight new random swarms.";

type Action = "advance" | "back" | "skip";

class ChemistryScreen extends SessionScreen<ChemistryState> {
  private readonly bar = shortcutBar(SHORTCUTS);
  private treeToken = 0;

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "swarm-chemistry", SHORTCUTS, NO_CHEMISTRY);
  }

  protected body(st: ChemistryState, s: SessionState): TemplateResult {
    const blocked = st.loading || st.acting;
    const grid = st.shown === null ? [] : repeat(st.tiles, (t) => t.key, (t, i) => this.tile(st, t, i, blocked));
    return html`<div class="chem-layout">
      <div class="chem-main">
        <div class="chem-grid" aria-label="Swarms of this generation" data-testid="chem-grid" data-generation=${st.shown ?? ""} data-ready=${String(st.ready)}>${grid}</div>
        ${this.bar}
      </div>
      <aside class="panel side">
        <h2 class="gen-title" data-testid="generation">${st.shown === null ? "" : `Generation ${st.shownNumber ?? s.generation_number ?? "…"}`}</h2>
        <p class="muted">${st.shown === null ? "" : selectionText(st.selected)}</p>
        <p class="message${st.message ? " visible" : ""}" role="alert" aria-live="assertive">${st.message}</p>
        <div class="side-actions">
          <div class="action-row"><button type="button" class="primary" ?disabled=${blocked || !canAdvance(st.selected)} @click=${() => void this.act("advance")}>Advance</button>${key("Enter")}</div>
          <div class="action-row"><button type="button" ?disabled=${blocked || !s.can_back} @click=${() => void this.act("back")}>Back</button>${key("B")}</div>
          <div class="action-row"><button type="button" ?disabled=${blocked} @click=${() => void this.act("skip")}>Skip</button>${key("K")}</div>
        </div>
        <p class="load-info muted" aria-live="polite">${this.loadText}</p>
        <h2 class="sub">History</h2>
        <ol class="history" aria-label="History of generations">${st.shown === null ? [] : this.history(st, blocked)}</ol>
      </aside>
    </div>`;
  }

  private tile(st: ChemistryState, t: Tile, i: number, blocked: boolean): TemplateResult {
    return html`<div class="tile" data-key=${t.key}>
      <button type="button" class="tile-select" aria-pressed=${String(st.selected.includes(i))} aria-label="Select swarm ${i + 1}" data-tile=${i} data-shortcut-enter="true" ?disabled=${blocked} @click=${() => this.toggle(i)}>
        ${gif(t.gif_url, `Swarm ${i + 1}`)}<span class="tile-num" aria-hidden="true">${i + 1}</span>
      </button>
      ${runLegend(t, this.link.session)}
      <button type="button" class="tile-save subtle" ?disabled=${blocked} @click=${() => void this.saveTile(i)}>Save swarm ${i + 1}</button>
    </div>`;
  }

  private history(st: ChemistryState, blocked: boolean): TemplateResult[] {
    return st.tree.rows(st.shown).map((row) => {
      const id = row.node.id;
      const title = row.current ? "shown now" : `show generation ${row.node.generation_number} again (${describeNode(row.node)})`;
      return html`<li style="--depth:${row.depth}">
        <button type="button" class="history-node${row.current ? " current" : ""}${row.onPath ? " on-path" : ""}" ?disabled=${row.current || blocked} aria-current=${row.current ? "step" : nothing} title=${title} data-node=${id} @click=${() => void this.goto(id)}>
          <span class="history-gen">${st.tree.label(id)}</span><span class="history-desc">${describeNode(row.node)}</span>
        </button>
      </li>`;
    });
  }

  /** Fetch the tree from the server (it grows on Advance and Skip); newest answer wins. */
  private async refreshTree(): Promise<void> {
    const mine = ++this.treeToken;
    try {
      const nodes = await this.ctx.api.tree(this.id);
      if (mine === this.treeToken) this.update((st) => ({ ...st, tree: new HistoryTree(nodes) }));
    } catch (e) {
      if (mine === this.treeToken) this.ctx.notify.error(e, "Loading the history");
    }
  }

  /** Show a session state: preload its 8 GIFs (the old tiles keep playing), then swap. */
  protected async adopt(s: SessionState): Promise<void> {
    if (!this.state.tree.nodes.has(s.generation)) void this.refreshTree();
    if (s.generation === this.state.shown || !s.current) {
      this.supersede();
      this.update((st) => refreshed(st, s.generation, s.current?.tiles ?? null));
      return;
    }
    this.update(loadingNext);
    const next = s.current.tiles;
    if (!(await this.preload(next.map((t) => t.gif_url), "animations"))) return;
    this.update((st) => showingNode(st, s.generation, s.generation_number, next));
    this.reportShown(s.generation);
  }

  private toggle(i: number): void {
    const st = this.state;
    if (st.loading || st.acting) return;
    const r = toggled(st, i);
    if (st.shown !== null && r.changed) this.reportSelection(st.shown, i, r.state.selected.includes(i));
    this.update(() => r.state);
  }

  private async act(kind: Action): Promise<void> {
    const st = this.state;
    if (st.shown === null || st.loading || st.acting) return;
    if (kind === "advance") {
      const refused = advanceRefused(st);
      if (refused) return this.update(() => refused);
    }
    const sel = [...st.selected];
    const api = this.ctx.api;
    await this.move(`Could not ${kind}`, () => (kind === "advance" ? api.advance(this.id, sel) : kind === "back" ? api.back(this.id) : api.skip(this.id)));
  }

  /** Show any generation of the tree again (the server restores it exactly). */
  private async goto(target: number): Promise<void> {
    const st = this.state;
    if (st.shown === null || st.loading || st.acting || target === st.shown) return;
    await this.move("Could not show that generation", () => this.ctx.api.goto(this.id, target));
  }

  /** One request that moves the session; its answer is adopted, a failure keeps the tiles. */
  private async move(doing: string, request: () => Promise<SessionState>): Promise<void> {
    this.update((st) => ({ ...leaving(st), acting: true, message: "" }));
    try {
      const s = await request();
      this.update((st) => ({ ...st, acting: false }));
      this.link.apply(s);
    } catch (e) {
      this.ctx.notify.error(e, doing);
      this.update((st) => ({ ...staying(st), acting: false }));
    }
  }

  private async saveTile(i: number): Promise<void> {
    const { shown, tiles } = this.state;
    if (shown === null || !tiles[i]) return;
    await this.link.saveTile(shown, i, `Save swarm ${i + 1}`, tiles[i].gif_url, tiles[i].suggestions);
  }

  protected onEvent(e: SessionEvent): void {
    // The shown tiles' label suggestions arrive after the advance: keep them for Save.
    if (e.type === "suggestions-ready") this.update((st) => suggestionsArrived(st, e.generation, e.tiles));
    // Another tab moved the session: catch up.
    const moved = e.type === "generation-ready" && e.generation !== this.state.shown && this.link.session?.generation === this.state.shown;
    if (moved && !this.state.loading) void this.link.reload();
  }

  protected onShortcut(action: string): void {
    const [name, arg] = parseAction(action);
    if (name === "toggle" && arg !== null) this.toggle(arg);
    else if (name === "advance" || name === "back" || name === "skip") void this.act(name);
  }
}

export function chemistryView(ctx: AppContext, route: Route): View {
  if (route.id === null) return { el: h("div", { class: "screen" }, sessionStartPanel(ctx, "swarm-chemistry", INTRO)) };
  return new ChemistryScreen(ctx, route.id).start();
}
