// What the session screens share, and the one pattern each of them follows: a state object
// (the screen's own ``S`` beside the session the link holds), pure functions that make the
// next state (lib/*State.ts, unit-tested), and one ``body`` template rendered by lit-html
// after every change (``update``). The shell draws the header, the failure notice and the
// live indicator; it preloads the next generation's GIFs (the shown ones keep playing) and
// polls while the server computes.

import { html, render, nothing, type TemplateResult } from "lit-html";
import type { SessionState } from "../api/client";
import type { SessionEvent } from "../api/events";
import type { Shortcut } from "../lib/keys";
import type { SessionMode } from "../lib/router";
import type { AppContext, View } from "./context";
import { h } from "./dom";
import { preloadAll } from "./images";
import { SessionLink, sessionHeader } from "./session";

/** What the shell itself shows beside the screen's state. */
interface Shell {
  retrying: boolean;
  /** "Loading animations 3/8…", or why some failed; "" when nothing is loading. */
  loadText: string;
}

export abstract class SessionScreen<S> implements View {
  readonly el: HTMLElement;
  readonly link: SessionLink;
  protected state: S;
  private shell: Shell = { retrying: false, loadText: "" };
  private lastShown: number | null = null;
  private token = 0;
  private poll: number | null = null;
  private readonly unbind: () => void;

  constructor(
    protected readonly ctx: AppContext,
    readonly id: number,
    mode: SessionMode,
    shortcuts: Shortcut[],
    initial: S,
  ) {
    this.state = initial;
    this.el = h("div", { class: `screen ${mode}` });
    this.link = new SessionLink(ctx, id, mode, {
      onSession: (s) => void this.receive(s),
      onEvent: (e) => this.event(e),
      onConnection: () => this.draw(),
    });
    this.unbind = ctx.keys.bind(shortcuts, (a) => this.onShortcut(a));
    this.draw();
  }

  /** Connect; called once the subclass is fully built. */
  start(): this {
    void this.link.start();
    return this;
  }

  /** The screen below the header, from the state (called on every change). */
  protected abstract body(state: S, session: SessionState): TemplateResult;
  /** Take a session state (from a load, an action or a reconnect) into the screen's state. */
  protected abstract adopt(s: SessionState): Promise<void>;
  protected abstract onShortcut(action: string): void;
  /** A pushed event, already merged into ``link.session``; the screen is redrawn after it. */
  protected onEvent(_e: SessionEvent): void {}

  /** The next state from a pure function of the current one; redraws. */
  protected update(next: (s: S) => S): void {
    this.state = next(this.state);
    this.draw();
  }

  /** Render the whole screen from the session, the shell and the state. */
  protected draw(): void {
    render(this.template(), this.el);
  }

  /** The text of the preload in flight ("" when none), for the screen's loading line. */
  protected get loadText(): string {
    return this.shell.loadText;
  }

  private template(): TemplateResult {
    const s = this.link.session;
    if (!s) return html`<p class="muted">Loading session…</p>`;
    return html`${sessionHeader(this.ctx, s, this.link.connection)}${this.failure(s)}${this.body(this.state, s)}`;
  }

  /** A failed session says why and offers to retry it (it stays failed until then). */
  private failure(s: SessionState): TemplateResult | typeof nothing {
    if (s.status !== "failed") return nothing;
    return html`<div class="failure" role="alert" data-testid="session-failed">
      <strong>This session stopped: </strong><span>${s.error ?? "unknown error"}</span>
      <button type="button" class="primary" ?disabled=${this.shell.retrying} @click=${() => void this.retry()}>Retry</button>
    </div>`;
  }

  private event(e: SessionEvent): void {
    if (e.type === "status") void this.link.reload();
    this.onEvent(e);
    this.draw();
  }

  private async receive(s: SessionState): Promise<void> {
    this.draw();
    await this.adopt(s);
  }

  private async retry(): Promise<void> {
    this.setShell({ retrying: true });
    try {
      this.link.apply(await this.ctx.api.retry(this.id));
    } catch (e) {
      this.ctx.notify.error(e, "Could not retry the session");
    } finally {
      this.setShell({ retrying: false });
    }
  }

  private setShell(patch: Partial<Shell>): void {
    this.shell = { ...this.shell, ...patch };
    this.draw();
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

  /** Preload ``urls``, the progress in ``loadText``; false when a newer state arrived meanwhile. */
  protected async preload(urls: string[], what: string): Promise<boolean> {
    const mine = ++this.token;
    const report = await preloadAll(urls, 20000, (d, n) => {
      if (mine === this.token) this.setShell({ loadText: d < n ? `Loading ${what} ${d}/${n}…` : "" });
    });
    if (mine !== this.token) return false;
    this.setShell({ loadText: report.failed.length ? `${report.failed.length} animation(s) failed to load; they retry by themselves.` : "" });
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

  /** Saved discoveries of this session in one generation: tile -> label. */
  protected async savedLabels(s: SessionState, generation: number): Promise<Map<number, string>> {
    const tax = await this.ctx.api.taxonomy(s.taxonomy_id).catch(() => null);
    const mine = (tax?.discoveries ?? []).filter((d) => d.session_id === this.id && d.generation === generation && d.tile !== null);
    return new Map(mine.map((d) => [d.tile as number, d.label]));
  }

  destroy(): void {
    this.unbind();
    this.polling(false);
    this.supersede();
    this.link.close();
  }
}
