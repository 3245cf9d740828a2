// A session screen's connection: load the session, follow its live events, catch up after a
// reconnect, save tiles as discoveries.

import { html, type TemplateResult } from "lit-html";
import type { SessionState } from "../api/client";
import { SessionSocket, type ConnectionState, type SessionEvent } from "../api/events";
import { routePath, screenTitle, type SessionMode } from "../lib/router";
import { applyEvent } from "../lib/sessionState";
import type { AppContext } from "./context";
import type { SuggestedLabel } from "../lib/labels";
import { pickLabel } from "./labelPicker";
import { legend } from "./legend";
import { isPaper, summaryOf } from "../lib/models";
import type { ModelSummary } from "../api/models";

const modelText = (m: ModelSummary): string => (isPaper(m) ? "" : `model ${m.name} · `);

export interface SessionHooks {
  onSession: (s: SessionState) => void;
  /** After the event was merged into ``link.session`` (applyEvent). */
  onEvent?: (e: SessionEvent) => void;
  /** The live connection changed (the header's indicator shows it). */
  onConnection?: (c: Connection) => void;
}

/** The live connection as the header shows it. */
export interface Connection {
  state: ConnectionState;
  detail: string;
}

const CONNECTION_TEXT: Record<ConnectionState, string> = { connecting: "connecting…", open: "live", reconnecting: "reconnecting…", closed: "offline" };

export class SessionLink {
  session: SessionState | null = null;
  connection: Connection = { state: "connecting", detail: "live connection" };
  private socket: SessionSocket | null = null;
  private closed = false;
  private readonly listeners = new Set<(s: SessionState) => void>();

  constructor(
    private readonly ctx: AppContext,
    readonly id: number,
    readonly mode: SessionMode,
    private readonly hooks: SessionHooks,
  ) {}

  /** Fetch the session (and redirect when the id belongs to another mode); then go live. */
  async start(): Promise<SessionState | null> {
    const s = await this.reload();
    if (!s) return null;
    if (s.mode !== this.mode) {
      this.ctx.notify.show(`Session ${s.id} is a ${screenTitle(s.mode)} session; opened it there.`);
      this.ctx.navigate(routePath(s.mode, s.id), true);
      return null;
    }
    this.socket = new SessionSocket(this.id, {
      onEvent: (e) => this.event(e),
      onReconnect: () => void this.reload(),
      onState: (st, detail) => this.connState(st, detail),
    });
    return s;
  }

  async reload(): Promise<SessionState | null> {
    try {
      const s = await this.ctx.api.session(this.id);
      if (this.closed) return null;
      this.apply(s);
      return s;
    } catch (e) {
      this.ctx.notify.error(e, `Loading session ${this.id}`);
      return null;
    }
  }

  /** Adopt a session state returned by an action (advance, next, …). */
  apply(s: SessionState): void {
    this.session = s;
    this.hooks.onSession(s);
    this.listeners.forEach((fn) => fn(s));
  }

  /** Be told of every session state the screen adopts (a study follows its budget so). */
  subscribe(fn: (s: SessionState) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private event(e: SessionEvent): void {
    if (this.closed) return;
    if (e.type === "error") this.ctx.notify.show(`Session ${this.id} failed: ${e.detail}`, "error");
    if (this.session) this.session = applyEvent(this.session, e);
    this.hooks.onEvent?.(e);
  }

  private connState(st: ConnectionState, detail?: string): void {
    this.connection = { state: st, detail: detail ?? "live connection to the server" };
    this.hooks.onConnection?.(this.connection);
    if (st === "closed" && detail) this.ctx.notify.show(detail, "error");
  }

  /** Drop the live connection (it comes back by itself); for tests of the reconnect. */
  dropConnection(): void {
    this.socket?.drop();
  }

  /** Ask for a label and save tile ``tile`` of ``generation``; returns the label or null. */
  async saveTile(generation: number, tile: number, title: string, imageUrl?: string, suggestions: readonly SuggestedLabel[] = []): Promise<string | null> {
    const s = this.session;
    if (!s) return null;
    await this.ctx.taxonomies.refresh().catch(() => undefined);
    const picked = await pickLabel({ title, labels: this.ctx.taxonomies.labels(s.taxonomy_id), imageUrl, suggestions });
    if (!picked) return null;
    try {
      await this.ctx.api.saveDiscovery(s.taxonomy_id, { session_id: s.id, generation, tile, label: picked.label, note: picked.note });
    } catch (e) {
      this.ctx.notify.error(e, "Could not save");
      return null;
    }
    this.ctx.notify.success(`Saved as “${picked.label}”${picked.isNew ? " (new label)" : ""}.`);
    void this.ctx.taxonomies.refresh().catch(() => undefined);
    await this.reload();
    return picked.label;
  }

  close(): void {
    this.closed = true;
    this.socket?.close();
  }
}

/** The live indicator. */
export function connectionBadge(c: Connection): TemplateResult {
  return html`<span class="conn conn-${c.state}" role="status" title=${c.detail}>${CONNECTION_TEXT[c.state]}</span>`;
}

export function discoveryCount(n: number): TemplateResult {
  return html`<span class="count" data-testid="discovery-count"><strong>${n}</strong>${n === 1 ? " distinct behaviour found" : " distinct behaviours found"}</span>`;
}

/** "HIL-NS session 3 · seed 0 · into Paper behaviours", the count and the live indicator (in a
 *  participant's study view, under the study's own heading: the mode only, and no way to
 *  other sessions). */
export function sessionHeader(ctx: AppContext, s: SessionState, c: Connection): TemplateResult {
  const count = discoveryCount(s.discovery_count);
  if (ctx.embedded) {
    return html`<div class="session-head"><h2>${screenTitle(s.mode)}</h2>${legend(summaryOf(s))}<span class="spacer"></span>${count}${connectionBadge(c)}</div>`;
  }
  const tax = ctx.taxonomies.byId(s.taxonomy_id);
  return html`<div class="session-head">
    <h1>${screenTitle(s.mode)} session ${s.id}</h1>
    <span class="muted">${modelText(summaryOf(s))}seed ${s.seed}${tax ? ` · saving into ${tax.name}` : ""}</span>
    ${legend(summaryOf(s))}
    <span class="spacer"></span>
    ${count}${connectionBadge(c)}
    <a href=${routePath(s.mode)} class="button subtle">All sessions</a>
  </div>`;
}
