// HIL-NS: novelty search runs ahead; the person sees each generation's 3 most novel behaviours,
// saves the interesting ones with a label and moves to the next generation.

import { archiveNote, fetchArchive } from "../api/archive";
import type { SessionState, Tile } from "../api/client";
import type { SessionEvent } from "../api/events";
import { aheadText, formatNumber, generationText, learningText } from "../lib/format";
import { digitShortcuts, parseAction, type Shortcut } from "../lib/keys";
import { archivePoints } from "../lib/mapPoints";
import type { Route } from "../lib/router";
import { BehaviourMap, simulatedGif } from "../ui/behaviourMap";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h, kbd, replace } from "../ui/dom";
import { busy } from "../ui/notify";
import { SessionScreen } from "../ui/sessionScreen";
import { sessionStartPanel } from "../ui/sessionStart";
import { gifImage, placeholder } from "../ui/tile";

const SHORTCUTS: Shortcut[] = [
  ...digitShortcuts(3, "save", "save that behaviour"),
  { keys: ["n"], action: "next", description: "Next generation" },
  { keys: ["b"], action: "back", description: "previous generation" },
];

const INTRO =
  "Novelty search evolves the swarm controllers; after each generation you see its three most novel behaviours and save the ones worth naming. The search runs ahead of you, so the next generation is usually ready.";

class HilNsScreen extends SessionScreen {
  private shown: number | null = null;
  private tiles: Tile[] = [];
  private saved = new Map<number, string>(); // tile -> label, for the shown generation
  private waitingFor: number | null = null;
  private readonly row = h("div", { class: "ns-row", "data-testid": "ns-tiles" });
  private readonly genTitle = h("h2", { class: "gen-title", "data-testid": "generation" });
  private readonly ahead = h("p", { class: "muted", "data-testid": "ahead" });
  private readonly learned = h("p", { class: "muted learning", "data-testid": "learning" });
  private readonly wait = h("p", { class: "load-info", "aria-live": "polite" });
  private readonly next = h("button", { type: "button", class: "primary", onclick: () => void this.go("next") }, "Next generation");
  private readonly prev = h("button", { type: "button", onclick: () => void this.go("back") }, "Previous");
  readonly map: BehaviourMap;

  constructor(ctx: AppContext, id: number) {
    super(ctx, id, "hil-ns", SHORTCUTS);
    this.map = new BehaviourMap({ colourBy: "generation", resolveGif: (p) => simulatedGif(ctx.api, this.link.session!.params)(p), onError: (e) => ctx.notify.error(e, "Playing that swarm") });
  }

  protected body(): HTMLElement {
    const side = h(
      "aside",
      { class: "panel side" },
      this.genTitle,
      this.ahead,
      this.learned,
      h("div", { class: "side-actions" }, h("div", { class: "action-row" }, this.next, kbd("N")), h("div", { class: "action-row" }, this.prev, kbd("B"))),
      this.wait,
      this.map.el,
    );
    return h("div", { class: "ns-layout" }, h("div", { class: "ns-main" }, this.row, shortcutBar(SHORTCUTS)), side);
  }

  private controls(): void {
    const s = this.link.session;
    const total = s?.progress.generations_total ?? null;
    const busyNow = this.waitingFor !== null;
    this.next.disabled = busyNow || this.shown === null || (total !== null && this.shown + 1 >= total);
    this.prev.disabled = busyNow || !s?.can_back;
    this.row.querySelectorAll<HTMLButtonElement>("button.tile-save").forEach((b) => {
      b.disabled = busyNow;
    });
  }

  private renderStatus(): void {
    const s = this.link.session;
    if (!s) return;
    const g = this.shown ?? s.generation;
    this.genTitle.textContent = generationText(g, s.progress.generations_total);
    this.ahead.textContent = `${aheadText(g, s.progress)} · ${s.progress.simulations_done} simulations done`;
    this.learned.textContent = learningText(s);
    this.learned.hidden = !this.learned.textContent;
    this.updateCount();
    this.controls();
  }

  private tile(t: Tile, i: number): HTMLElement {
    const label = this.saved.get(i);
    const meta = h("div", { class: "ns-meta" },
      h("span", { class: "tile-num" }, String(i + 1)),
      h("span", { class: "score", title: "novelty: mean distance to the k nearest behaviours in the archive" }, `novelty ${formatNumber(t.score ?? null)}`),
      h("span", { class: "spacer" }),
      label ? h("span", { class: "badge" }, `✓ ${label}`) : null);
    const save = h("div", { class: "action-row" },
      h("button", { type: "button", class: "tile-save", onclick: () => void this.save(i) }, `Save behaviour ${i + 1}`), kbd(String(i + 1)));
    return h("figure", { class: `ns-tile${label ? " saved" : ""}`, "data-key": t.key }, gifImage(t.gif_url, `Behaviour ${i + 1}`), h("figcaption", {}, meta, save));
  }

  private renderTiles(): void {
    replace(this.row, this.tiles.map((t, i) => this.tile(t, i)));
    this.row.dataset.generation = String(this.shown);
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
      this.waitingFor = s.generation;
      this.wait.replaceChildren(h("span", { class: "spinner" }), ` Generation ${s.generation + 1} is being computed; the current behaviours keep playing.`);
      if (this.shown === null) replace(this.row, [1, 2, 3].map(() => placeholder("computing…")));
      this.polling(true);
      this.renderStatus();
      return;
    }
    if (s.generation === this.shown) {
      this.tiles = s.current.tiles; // the same behaviours, maybe fresher suggestions
      this.supersede();
      this.waitingFor = null;
      this.wait.textContent = "";
      this.renderStatus();
      return;
    }
    this.waitingFor = s.generation;
    this.controls();
    const saved = this.savedLabels(s, s.generation);
    if (!(await this.preload(s.current.tiles.map((t) => t.gif_url), this.wait, "behaviours"))) return;
    this.polling(false);
    this.shown = s.generation;
    this.tiles = s.current.tiles;
    this.saved = await saved;
    this.waitingFor = null;
    this.renderTiles();
    this.row.dataset.ready = "true";
    this.reportShown(s.generation);
    this.renderStatus();
    void this.refreshMap();
  }

  protected onEvent(e: SessionEvent): void {
    const s = this.link.session;
    if (!s) return;
    if (e.type === "progress") {
      const { generations_done, generations_total, simulations_done, phase, queue_position } = e;
      s.progress = { generations_done, generations_total, simulations_done, phase, queue_position };
      this.renderStatus();
    } else if (e.type === "generation-ready") {
      if (this.waitingFor === e.generation && this.shown !== e.generation) void this.link.reload();
      else void this.refreshMap();
    } else if (e.type === "discoveries") this.renderStatus();
  }

  private async go(kind: "next" | "back"): Promise<void> {
    if (this.waitingFor !== null || this.shown === null) return;
    this.row.dataset.ready = "false";
    const doing = kind === "next" ? "Could not move to the next generation" : "Could not go back";
    const s = await busy([this.next, this.prev], this.ctx.notify, doing, () => (kind === "next" ? this.ctx.api.next(this.id) : this.ctx.api.back(this.id)));
    if (s) this.link.apply(s);
    else this.row.dataset.ready = "true";
  }

  private async save(i: number): Promise<void> {
    if (this.shown === null || !this.tiles[i] || this.waitingFor !== null) return;
    const g = this.shown;
    const label = await this.link.saveTile(g, i, `Save behaviour ${i + 1}`, this.tiles[i].gif_url, this.tiles[i].suggestions);
    if (label && this.shown === g) {
      this.saved.set(i, label);
      this.renderTiles();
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
