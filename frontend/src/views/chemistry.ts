// Swarm Chemistry: 8 animated tiles (4 x 2); select 1 or 2 and Advance, or Back, or Skip; the
// server's tree of generations, where clicking any node shows that generation again.

import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { describeNode, HistoryTree } from "../lib/history";
import { withSuggestions } from "../lib/labels";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import type { Route } from "../lib/router";
import { canAdvance, toggleTile } from "../lib/selection";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h, kbd, replace } from "../ui/dom";
import { busy } from "../ui/notify";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gifImage } from "../ui/tile";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(8, "toggle", "select / deselect a swarm"),
  { keys: ["Enter"], action: "advance", description: "Advance" },
  { keys: ["b"], action: "back", description: "Back" },
  { keys: ["k"], action: "skip", description: "Skip" },
];

const INTRO =
  "Eight swarms at a time. Pick one or two you find interesting and Advance: one is mutated, two are bred. Back returns to the previous generation exactly; Skip shows eight new random swarms.";

type Action = "advance" | "back" | "skip";

class ChemistryScreen extends SessionScreen {
  private tree = new HistoryTree();
  private treeToken = 0;
  private shown: number | null = null; // the tree node whose tiles are displayed
  private shownNumber: number | null = null; // its generation number (depth + 1)
  private tiles: Tile[] = [];
  private selected: number[] = [];
  private loading = false;
  private readonly grid = h("div", { class: "chem-grid", "aria-label": "Swarms of this generation", "data-testid": "chem-grid" });
  private readonly message = h("p", { class: "message", role: "alert", "aria-live": "assertive" });
  private readonly genTitle = h("h2", { class: "gen-title", "data-testid": "generation" });
  private readonly selInfo = h("p", { class: "muted" });
  private readonly loadInfo = h("p", { class: "load-info muted", "aria-live": "polite" });
  private readonly history = h("ol", { class: "history", "aria-label": "History of generations" });
  private readonly buttons: Record<Action, HTMLButtonElement> = {
    advance: h("button", { type: "button", class: "primary", onclick: () => void this.act("advance") }, "Advance"),
    back: h("button", { type: "button", onclick: () => void this.act("back") }, "Back"),
    skip: h("button", { type: "button", onclick: () => void this.act("skip") }, "Skip"),
  };

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "swarm-chemistry", SHORTCUTS);
  }

  /** Fetch the tree from the server (it grows on Advance and Skip); newest answer wins. */
  private async refreshTree(): Promise<void> {
    const mine = ++this.treeToken;
    try {
      const nodes = await this.ctx.api.tree(this.id);
      if (mine !== this.treeToken) return;
      this.tree = new HistoryTree(nodes);
      this.renderHistory();
    } catch (e) {
      if (mine === this.treeToken) this.ctx.notify.error(e, "Loading the history");
    }
  }

  protected body(): HTMLElement {
    const b = this.buttons;
    const side = h(
      "aside",
      { class: "panel side" },
      this.genTitle,
      this.selInfo,
      this.message,
      h("div", { class: "side-actions" },
        h("div", { class: "action-row" }, b.advance, kbd("Enter")),
        h("div", { class: "action-row" }, b.back, kbd("B")),
        h("div", { class: "action-row" }, b.skip, kbd("K"))),
      this.loadInfo,
      h("h2", { class: "sub" }, "History"),
      this.history,
    );
    return h("div", { class: "chem-layout" }, h("div", { class: "chem-main" }, this.grid, shortcutBar(SHORTCUTS)), side);
  }

  /** Show a session state: preload its 8 GIFs (the old tiles keep playing), then swap. */
  protected async adopt(s: SessionState): Promise<void> {
    if (!this.tree.nodes.has(s.generation)) void this.refreshTree();
    if (s.current && s.generation === this.shown) this.tiles = s.current.tiles; // fresher suggestions
    if (s.generation === this.shown || !s.current) {
      this.supersede();
      this.loading = false;
      this.renderStatic();
      return;
    }
    this.loading = true;
    this.controls();
    const next = s.current.tiles;
    if (!(await this.preload(next.map((t) => t.gif_url), this.loadInfo, "animations"))) return;
    this.shown = s.generation;
    this.shownNumber = s.generation_number;
    this.tiles = next;
    this.selected = [];
    this.loading = false;
    this.renderTiles();
    this.grid.dataset.ready = "true";
    this.reportShown(s.generation);
    this.renderStatic();
  }

  private controls(): void {
    const b = this.buttons;
    b.advance.disabled = this.loading || !canAdvance(this.selected);
    b.back.disabled = this.loading || !this.link.session?.can_back;
    b.skip.disabled = this.loading;
    this.selInfo.textContent = this.selected.length
      ? `Selected: swarm${this.selected.length > 1 ? "s" : ""} ${this.selected.map((t) => t + 1).join(" and ")}`
      : "Select 1 or 2 swarms to advance.";
    this.grid.querySelectorAll<HTMLButtonElement>("button.tile-select").forEach((btn) => {
      btn.setAttribute("aria-pressed", String(this.selected.includes(Number(btn.dataset.tile))));
      btn.disabled = this.loading;
    });
    this.grid.querySelectorAll<HTMLButtonElement>("button.tile-save").forEach((btn) => {
      btn.disabled = this.loading;
    });
    this.history.querySelectorAll<HTMLButtonElement>("button.history-node").forEach((btn) => {
      btn.disabled = this.loading || btn.classList.contains("current");
    });
  }

  private renderHistory(): void {
    const current = this.shown;
    const rows = this.tree.rows(current).map((row) => {
      const id = row.node.id;
      const title = row.current ? "shown now" : `show generation ${row.node.generation_number} again (${describeNode(row.node)})`;
      const btn = h(
        "button",
        { type: "button", class: `history-node${row.current ? " current" : ""}${row.onPath ? " on-path" : ""}`, disabled: row.current || this.loading, "aria-current": row.current ? "step" : undefined, title, dataset: { node: String(id) }, onclick: () => void this.goto(id) },
        h("span", { class: "history-gen" }, this.tree.label(id)),
        h("span", { class: "history-desc" }, describeNode(row.node)),
      );
      return h("li", { style: `--depth:${row.depth}` }, btn);
    });
    replace(this.history, rows);
  }

  private renderTiles(): void {
    const tiles = this.tiles.map((t, i) => {
      const sel = h(
        "button",
        { type: "button", class: "tile-select", "aria-pressed": "false", "aria-label": `Select swarm ${i + 1}`, dataset: { tile: String(i), shortcutEnter: "true" }, onclick: () => this.toggle(i) },
        gifImage(t.gif_url, `Swarm ${i + 1}`),
        h("span", { class: "tile-num", "aria-hidden": "true" }, String(i + 1)),
      );
      const save = h("button", { type: "button", class: "tile-save subtle", onclick: () => void this.saveTile(i) }, `Save swarm ${i + 1}`);
      return h("div", { class: "tile", "data-key": t.key }, sel, save);
    });
    replace(this.grid, tiles);
    this.grid.dataset.generation = String(this.shown);
  }

  private renderStatic(): void {
    if (this.shown === null) return;
    this.genTitle.textContent = `Generation ${this.shownNumber ?? this.link.session?.generation_number ?? "…"}`;
    this.updateCount();
    this.renderHistory();
    this.controls();
  }

  private toggle(i: number): void {
    if (this.loading) return;
    const r = toggleTile(this.selected, i, this.tiles.length);
    const was = this.selected.includes(i);
    this.selected = r.selected;
    if (this.shown !== null && was !== this.selected.includes(i)) this.reportSelection(this.shown, i, !was);
    this.showMessage(r.refused ?? "");
    this.controls();
  }

  private showMessage(text: string): void {
    this.message.textContent = text;
    this.message.classList.toggle("visible", Boolean(text));
  }

  private async act(kind: Action): Promise<void> {
    if (this.shown === null || this.loading) return;
    if (kind === "advance" && !canAdvance(this.selected)) {
      this.showMessage("Select 1 or 2 swarms first, then Advance.");
      return;
    }
    this.showMessage("");
    const sel = [...this.selected];
    const api = this.ctx.api;
    this.grid.dataset.ready = "false";
    const s = await busy(Object.values(this.buttons), this.ctx.notify, `Could not ${kind}`, () =>
      kind === "advance" ? api.advance(this.id, sel) : kind === "back" ? api.back(this.id) : api.skip(this.id),
    );
    if (!s) {
      this.grid.dataset.ready = "true";
      this.controls();
      return;
    }
    this.link.apply(s);
  }

  /** Show any generation of the tree again (the server restores it exactly). */
  private async goto(target: number): Promise<void> {
    if (this.shown === null || this.loading || target === this.shown) return;
    this.grid.dataset.ready = "false";
    const s = await busy(Object.values(this.buttons), this.ctx.notify, "Could not show that generation", () => this.ctx.api.goto(this.id, target));
    if (s) this.link.apply(s);
    else this.grid.dataset.ready = "true";
  }

  private async saveTile(i: number): Promise<void> {
    if (this.shown === null || !this.tiles[i]) return;
    await this.link.saveTile(this.shown, i, `Save swarm ${i + 1}`, this.tiles[i].gif_url, this.tiles[i].suggestions);
  }

  protected onEvent(e: SessionEvent): void {
    if (e.type === "discoveries") this.renderStatic();
    // The shown tiles' label suggestions arrive after the advance: keep them for Save.
    if (e.type === "suggestions-ready" && e.generation === this.shown) this.tiles = withSuggestions(this.tiles, e.tiles);
    // Another tab moved the session: catch up.
    const moved = e.type === "generation-ready" && e.generation !== this.shown && this.link.session?.generation === this.shown;
    if (moved && !this.loading) void this.link.reload();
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
