// Messages for people: errors from the server (never swallowed), and short confirmations.
// One state object (the toasts shown), one lit-html template.

import { html, render } from "lit-html";
import { repeat } from "lit-html/directives/repeat.js";
import { ApiError } from "../api/client";
import { h } from "./dom";

export type Tone = "error" | "info" | "success";

interface Toast {
  id: number;
  message: string;
  tone: Tone;
}

/** The newest toasts kept on screen at once. */
const MAX_SHOWN = 4;

export class Notifier {
  readonly el: HTMLElement;
  private toasts: readonly Toast[] = [];
  private next = 0;

  constructor() {
    this.el = h("div", { class: "toasts", "aria-live": "polite" });
  }

  show(message: string, tone: Tone = "info", ms = tone === "error" ? 9000 : 3500): void {
    const toast = { id: this.next++, message, tone };
    this.set([...this.toasts, toast].slice(-MAX_SHOWN));
    window.setTimeout(() => this.dismiss(toast.id), ms);
  }

  error(e: unknown, doing?: string): void {
    const msg = e instanceof ApiError || e instanceof Error ? e.message : String(e);
    this.show(doing ? `${doing}: ${msg}` : msg, "error");
    if (!(e instanceof ApiError)) console.error(e);
  }

  success(message: string): void {
    this.show(message, "success");
  }

  private dismiss(id: number): void {
    if (this.toasts.some((t) => t.id === id)) this.set(this.toasts.filter((t) => t.id !== id));
  }

  private set(toasts: readonly Toast[]): void {
    this.toasts = toasts;
    const toast = (t: Toast) => html`<div class="toast toast-${t.tone}" role=${t.tone === "error" ? "alert" : "status"}>
      <span>${t.message}</span><button class="toast-close" aria-label="Dismiss" type="button" @click=${() => this.dismiss(t.id)}>×</button>
    </div>`;
    render(html`${repeat(this.toasts, (t) => t.id, toast)}`, this.el);
  }
}
