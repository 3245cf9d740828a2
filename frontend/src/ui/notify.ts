// Messages for people: errors from the server (never swallowed), and short confirmations.

import { ApiError } from "../api/client";
import { h } from "./dom";

export type Tone = "error" | "info" | "success";

export class Notifier {
  readonly el: HTMLElement;

  constructor() {
    this.el = h("div", { class: "toasts", "aria-live": "polite" });
  }

  show(message: string, tone: Tone = "info", ms = tone === "error" ? 9000 : 3500): HTMLElement {
    const close = h("button", { class: "toast-close", "aria-label": "Dismiss", type: "button" }, "×");
    const toast = h("div", { class: `toast toast-${tone}`, role: tone === "error" ? "alert" : "status" }, h("span", {}, message), close);
    close.addEventListener("click", () => toast.remove());
    this.el.append(toast);
    while (this.el.children.length > 4) this.el.firstElementChild?.remove();
    window.setTimeout(() => toast.remove(), ms);
    return toast;
  }

  error(e: unknown, doing?: string): void {
    const msg = e instanceof ApiError || e instanceof Error ? e.message : String(e);
    this.show(doing ? `${doing}: ${msg}` : msg, "error");
    if (!(e instanceof ApiError)) console.error(e);
  }

  success(message: string): void {
    this.show(message, "success");
  }
}

/**
 * Run ``work`` with ``buttons`` disabled (and aria-busy) until it settles; errors go to the
 * notifier and come back as undefined, so a click handler never throws.
 */
export async function busy<T>(
  buttons: (HTMLButtonElement | HTMLInputElement | null | undefined)[],
  notifier: Notifier,
  doing: string,
  work: () => Promise<T>,
): Promise<T | undefined> {
  const live = buttons.filter((b): b is HTMLButtonElement | HTMLInputElement => Boolean(b));
  const before = live.map((b) => b.disabled);
  live.forEach((b) => {
    b.disabled = true;
    b.setAttribute("aria-busy", "true");
  });
  try {
    return await work();
  } catch (e) {
    notifier.error(e, doing);
    return undefined;
  } finally {
    live.forEach((b, i) => {
      b.removeAttribute("aria-busy");
      if (b.dataset.keepDisabled !== "true") b.disabled = before[i];
    });
  }
}
