// The live connection to a session (/api/sessions/{id}/events): reconnects with backoff and
// tells the screen to catch up (re-fetch the session) after every reconnect. The events are
// the backend's typed models (SessionEvent in the OpenAPI schema), never written here.

import { backoffDelay } from "../lib/backoff";
import type { SessionEvent } from "./client";

export type { SessionEvent } from "./client";

const EVENT_TYPES: ReadonlySet<string> = new Set<SessionEvent["type"]>([
  "hello",
  "generation-ready",
  "render-ready",
  "suggestions-ready",
  "progress",
  "discoveries",
  "status",
  "error",
]);

/** The one check at the network boundary: an object with a known ``type`` is an event. */
export function isSessionEvent(value: unknown): value is SessionEvent {
  return typeof value === "object" && value !== null && "type" in value && EVENT_TYPES.has(String(value.type));
}

export type ConnectionState = "connecting" | "open" | "reconnecting" | "closed";

export interface SessionSocketOptions {
  onEvent: (e: SessionEvent) => void;
  /** Called after a reconnect (not the first connect): re-fetch state, the screen catches up. */
  onReconnect?: () => void;
  onState?: (s: ConnectionState, detail?: string) => void;
  /** Builds the WebSocket; injectable for tests. */
  factory?: (url: string) => WebSocket;
}

export function eventsUrl(sessionId: number, loc: { protocol: string; host: string } = window.location): string {
  const proto = loc.protocol === "https:" ? "wss:" : "ws:";
  return `${proto}//${loc.host}/api/sessions/${sessionId}/events`;
}

export class SessionSocket {
  private ws: WebSocket | null = null;
  private attempt = 0;
  private timer: number | null = null;
  private stopped = false;
  private everOpened = false;

  constructor(
    readonly sessionId: number,
    private readonly opts: SessionSocketOptions,
  ) {
    this.connect();
  }

  private connect(): void {
    if (this.stopped) return;
    this.opts.onState?.(this.everOpened ? "reconnecting" : "connecting");
    const url = eventsUrl(this.sessionId);
    const ws = this.opts.factory ? this.opts.factory(url) : new WebSocket(url);
    this.ws = ws;
    ws.onopen = () => {
      const reconnected = this.everOpened;
      this.everOpened = true;
      this.attempt = 0;
      this.opts.onState?.("open");
      if (reconnected) this.opts.onReconnect?.();
    };
    ws.onmessage = (m) => {
      let data: unknown;
      try {
        data = JSON.parse(String(m.data));
      } catch (e) {
        console.error("bad event from the server", e);
        return;
      }
      if (isSessionEvent(data)) this.opts.onEvent(data);
      else console.error("unknown event from the server", data);
    };
    ws.onclose = (ev) => {
      this.ws = null;
      if (this.stopped) return;
      if (ev.code === 4404) {
        this.opts.onState?.("closed", ev.reason || "the session does not exist");
        return;
      }
      const delay = backoffDelay(this.attempt++);
      this.opts.onState?.("reconnecting", `live connection lost; retrying in ${(delay / 1000).toFixed(1)} s`);
      this.timer = window.setTimeout(() => this.connect(), delay);
    };
  }

  /** Drop the connection now (used by tests and on network changes); it reconnects by itself. */
  drop(): void {
    this.ws?.close();
  }

  close(): void {
    this.stopped = true;
    if (this.timer !== null) window.clearTimeout(this.timer);
    this.ws?.close();
    this.ws = null;
    this.opts.onState?.("closed");
  }
}
