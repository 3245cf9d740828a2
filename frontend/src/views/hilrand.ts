// HIL-Rand: the paper's 150 uniform random swarms, 8 to a page; save the interesting ones.

import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import type { Route } from "../lib/router";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h, kbd, replace } from "../ui/dom";
import { busy } from "../ui/notify";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gifImage } from "../ui/tile";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(8, "save", "save that swarm"),
  { keys: ["n"], action: "next", description: "next page" },
  { keys: ["b"], action: "back", description: "previous page" },
];

const INTRO = "The paper's baseline: 150 swarms drawn uniformly from the genome domain, eight to a page. Save and label every behaviour you recognise.";

class HilRandScreen extends SessionScreen {
  private shown: number | null = null;
  private tiles: Tile[] = [];
  private saved = new Map<number, string>();
  private loading = false;
  private readonly grid = h("div", { class: "chem-grid", "data-testid": "rand-grid" });
  private readonly pageTitle = h("h2", { class: "gen-title", "data-testid": "page" });
  private readonly progressText = h("p", { class: "muted" });
  private readonly bar = h("progress", { max: 1, value: 0, "aria-label": "Progress through the swarms" });
  private readonly loadInfo = h("p", { class: "load-info muted", "aria-live": "polite" });
  private readonly next = h("button", { type: "button", class: "primary", onclick: () => void this.go("next") }, "Next page");
  private readonly prev = h("button", { type: "button", onclick: () => void this.go("back") }, "Previous page");

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "hil-rand", SHORTCUTS);
  }

  private get samples(): number {
    return Number(this.link.session?.params.samples ?? 150);
  }

  private get pageSize(): number {
    return Number(this.link.session?.params.page_size ?? 8);
  }

  protected body(): HTMLElement {
    const side = h(
      "aside",
      { class: "panel side" },
      this.pageTitle,
      this.progressText,
      this.bar,
      h("div", { class: "side-actions" }, h("div", { class: "action-row" }, this.next, kbd("N")), h("div", { class: "action-row" }, this.prev, kbd("B"))),
      this.loadInfo,
    );
    return h("div", { class: "chem-layout" }, h("div", { class: "chem-main" }, this.grid, shortcutBar(SHORTCUTS)), side);
  }

  private renderStatus(): void {
    const s = this.link.session;
    if (!s || this.shown === null) return;
    const pages = s.progress.generations_total ?? 1;
    const first = this.shown * this.pageSize + 1;
    const last = Math.min(this.samples, first + this.tiles.length - 1);
    this.pageTitle.textContent = `Page ${this.shown + 1} of ${pages}`;
    this.progressText.textContent = `Swarms ${first}–${last} of ${this.samples}`;
    this.bar.value = last / this.samples;
    this.next.disabled = this.loading || this.shown + 1 >= pages;
    this.prev.disabled = this.loading || !s.can_back;
    this.updateCount();
  }

  private renderTiles(): void {
    const base = (this.shown ?? 0) * this.pageSize;
    const tiles = this.tiles.map((t, i) => {
      const label = this.saved.get(i);
      const frame = h("div", { class: "tile-frame" }, gifImage(t.gif_url, `Swarm ${base + i + 1}`), h("span", { class: "tile-num", "aria-hidden": "true" }, String(i + 1)));
      const foot = h("div", { class: "tile-foot" },
        label ? h("span", { class: "badge" }, `✓ ${label}`) : h("span", { class: "muted small" }, `#${base + i + 1}`),
        h("button", { type: "button", class: "tile-save subtle", onclick: () => void this.save(i), "aria-label": `Save swarm ${i + 1}` }, "Save"));
      return h("div", { class: `tile${label ? " saved" : ""}`, "data-key": t.key }, frame, foot);
    });
    replace(this.grid, tiles);
    this.grid.dataset.page = String(this.shown);
  }

  protected async adopt(s: SessionState): Promise<void> {
    if (s.current && s.generation === this.shown) this.tiles = s.current.tiles; // fresher suggestions
    if (!s.current || s.generation === this.shown) {
      this.supersede();
      this.loading = false;
      this.renderStatus();
      return;
    }
    this.loading = true;
    this.renderStatus();
    const saved = this.savedLabels(s, s.generation);
    if (!(await this.preload(s.current.tiles.map((t) => t.gif_url), this.loadInfo, "swarms"))) return;
    this.loading = false;
    this.shown = s.generation;
    this.tiles = s.current.tiles;
    this.saved = await saved;
    this.renderTiles();
    this.grid.dataset.ready = "true";
    this.reportShown(s.generation);
    this.renderStatus();
  }

  protected onEvent(e: SessionEvent): void {
    if (e.type === "discoveries") this.renderStatus();
  }

  private async go(kind: "next" | "back"): Promise<void> {
    if (this.loading || this.shown === null) return;
    this.grid.dataset.ready = "false";
    const doing = kind === "next" ? "Could not show the next page" : "Could not go back";
    const s = await busy([this.next, this.prev], this.ctx.notify, doing, () => (kind === "next" ? this.ctx.api.next(this.id) : this.ctx.api.back(this.id)));
    if (s) this.link.apply(s);
    else this.grid.dataset.ready = "true";
  }

  private async save(i: number): Promise<void> {
    if (this.shown === null || !this.tiles[i] || this.loading) return;
    const page = this.shown;
    const label = await this.link.saveTile(page, i, `Save swarm ${i + 1}`, this.tiles[i].gif_url, this.tiles[i].suggestions);
    if (label && this.shown === page) {
      this.saved.set(i, label);
      this.renderTiles();
    }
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
