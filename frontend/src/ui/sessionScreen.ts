// What the four session screens share: the header, the live link, shortcuts, preloading the
// next generation's GIFs (the shown ones keep playing) and polling while the server computes.

import type { SessionState } from "../api/client";
import type { SessionEvent } from "../api/events";
import type { Shortcut } from "../lib/keys";
import type { SessionMode } from "../lib/router";
import type { AppContext, View } from "./context";
import { h, replace } from "./dom";
import { preloadAll } from "./images";
import { busy } from "./notify";
import { discoveryCount, SessionLink, sessionHeader } from "./session";

export abstract class SessionScreen implements View {
  readonly el: HTMLElement;
  readonly link: SessionLink;
  protected readonly count = discoveryCount(0);
  private header: HTMLElement | null = null;
  private lastShown: number | null = null;
  private readonly failure = h("div", { class: "failure", role: "alert", hidden: true, "data-testid": "session-failed" });
  private token = 0;
  private poll: number | null = null;
  private readonly unbind: () => void;

  constructor(
    protected readonly ctx: AppContext,
    readonly id: number,
    mode: SessionMode,
    shortcuts: Shortcut[],
  ) {
    this.el = h("div", { class: `screen ${mode}` }, h("p", { class: "muted" }, "Loading session…"));
    this.link = new SessionLink(ctx, id, mode, { onSession: (s) => void this.receive(s), onEvent: (e) => this.event(e) });
    this.unbind = ctx.keys.bind(shortcuts, (a) => this.onShortcut(a));
  }

  /** Connect; called once the subclass is fully built. */
  start(): this {
    void this.link.start();
    return this;
  }

  /** The screen below the header (built once, on the first session state). */
  protected abstract body(): HTMLElement;
  /** Show a session state (from a load, an action or a reconnect). */
  protected abstract adopt(s: SessionState): Promise<void>;
  protected abstract onShortcut(action: string): void;
  protected onEvent(_e: SessionEvent): void {}

  private event(e: SessionEvent): void {
    if (e.type === "status") void this.link.reload();
    this.onEvent(e);
  }

  private async receive(s: SessionState): Promise<void> {
    if (!this.header) {
      this.header = sessionHeader(this.ctx, s, this.link, this.count);
      replace(this.el, this.header, this.failure, this.body());
    }
    this.showFailure(s);
    this.updateCount();
    await this.adopt(s);
  }

  /** A failed session says why and offers to retry it (it stays failed until then). */
  private showFailure(s: SessionState): void {
    this.failure.hidden = s.status !== "failed";
    if (s.status !== "failed") return;
    const retry = h("button", { type: "button", class: "primary", onclick: () => void this.retry(retry) }, "Retry");
    replace(this.failure, h("strong", {}, "This session stopped: "), h("span", {}, s.error ?? "unknown error"), " ", retry);
  }

  private async retry(button: HTMLButtonElement): Promise<void> {
    const s = await busy([button], this.ctx.notify, "Could not retry the session", () => this.ctx.api.retry(this.id));
    if (s) this.link.apply(s);
  }

  /** Tell the server a generation is on screen now (the decision log's "shown"), once per
   *  display: the time since shown of what the person then decides counts from here. */
  protected reportShown(generation: number): void {
    if (generation === this.lastShown) return;
    this.lastShown = generation;
    this.ctx.api.logEvent(this.id, { kind: "shown", generation, tile: null, detail: {} }).catch((e: unknown) => this.ctx.notify.error(e, "Logging what was shown"));
  }

  /** Log a tile's selection change (Swarm Chemistry). */
  protected reportSelection(generation: number, tile: number, selected: boolean): void {
    const kind = selected ? "selected" : "deselected";
    this.ctx.api.logEvent(this.id, { kind, generation, tile, detail: {} }).catch((e: unknown) => this.ctx.notify.error(e, "Logging a selection"));
  }

  /** Preload ``urls`` with progress in ``info``; false when a newer state arrived meanwhile. */
  protected async preload(urls: string[], info: HTMLElement, what: string): Promise<boolean> {
    const mine = ++this.token;
    const report = await preloadAll(urls, 20000, (d, n) => {
      if (mine === this.token) info.textContent = d < n ? `Loading ${what} ${d}/${n}…` : "";
    });
    if (mine !== this.token) return false;
    info.textContent = report.failed.length ? `${report.failed.length} animation(s) failed to load; they retry by themselves.` : "";
    return true;
  }

  /** Forget any preload in flight (its result is stale). */
  protected supersede(): void {
    this.token++;
  }

  /** Poll the session while the server computes (the live connection is the fast path). */
  protected polling(on: boolean, ms = 3000): void {
    if (on && this.poll === null) this.poll = window.setInterval(() => void this.link.reload(), ms);
    if (!on && this.poll !== null) {
      window.clearInterval(this.poll);
      this.poll = null;
    }
  }

  protected updateCount(): void {
    replace(this.count, ...discoveryCount(this.link.session?.discovery_count ?? 0).childNodes);
  }

  /** Saved discoveries of this session in one generation: tile -> label. */
  protected async savedLabels(s: SessionState, generation: number): Promise<Map<number, string>> {
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id).catch(() => null);
    const mine = (tax?.discoveries ?? []).filter((d) => d.session_id === this.id && d.generation === generation && d.tile !== null);
    return new Map(mine.map((d) => [d.tile as number, d.label]));
  }

  destroy(): void {
    this.unbind();
    this.polling(false);
    this.link.close();
  }
}
