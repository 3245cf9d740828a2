// Modal dialogs of our own (window.prompt blocks tests and looks poor): a text prompt and a
// confirmation. While any of them is open, screen shortcuts are paused.

import { html, render, type TemplateResult } from "lit-html";
import { h } from "./dom";

let openCount = 0;

/** True while one of our dialogs is open. */
export function modalOpen(): boolean {
  return openCount > 0;
}

/** Show ``dialog`` modally; returns the function that closes and removes it. */
export function openModal(dialog: HTMLDialogElement): () => void {
  document.body.append(dialog);
  openCount += 1;
  dialog.showModal();
  let closed = false;
  return () => {
    if (closed) return;
    closed = true;
    openCount = Math.max(0, openCount - 1);
    dialog.close();
    dialog.remove();
  };
}

/** A dialog of ours from its template; ``finish`` closes it and resolves the answer. */
function dialogOf<T>(title: string, body: (finish: (v: T) => void) => TemplateResult, onCancel: T, focus: string): Promise<T> {
  return new Promise((resolve) => {
    const dialog = h("dialog", { class: "picker", "aria-label": title });
    let close: () => void = () => undefined;
    const finish = (v: T): void => {
      close();
      resolve(v);
    };
    render(body(finish), dialog);
    close = openModal(dialog);
    dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      finish(onCancel);
    });
    const first = dialog.querySelector<HTMLElement>(focus);
    first?.focus();
    if (first instanceof HTMLInputElement) first.select();
  });
}

/** Ask for one line of text; null when cancelled. */
export function promptText(title: string, initial = "", confirmText = "OK"): Promise<string | null> {
  return dialogOf<string | null>(
    title,
    (finish) => {
      const value = (e: Event) => (e.currentTarget as HTMLElement).closest("dialog")!.querySelector<HTMLInputElement>("input")!.value;
      const key = (e: KeyboardEvent) => {
        if (e.key === "Enter") {
          e.preventDefault();
          finish(value(e));
        }
        e.stopPropagation(); // keys typed here never reach the screen's shortcuts
      };
      return html`<div @keydown=${key}><h2>${title}</h2><input type="text" .value=${initial} aria-label=${title} class="picker-input" />
        <div class="picker-actions"><span class="spacer"></span><button type="button" @click=${() => finish(null)}>Cancel</button><button type="button" class="primary" @click=${(e: Event) => finish(value(e))}>${confirmText}</button></div></div>`;
    },
    null,
    "input",
  );
}

/** A yes/no confirmation; resolves true when confirmed. */
export function confirmDialog(title: string, text: string, confirmText = "Delete"): Promise<boolean> {
  return dialogOf<boolean>(
    title,
    (finish) => html`<div @keydown=${(e: KeyboardEvent) => e.stopPropagation()}><h2>${title}</h2><p>${text}</p>
      <div class="picker-actions"><span class="spacer"></span><button type="button" class="cancel" @click=${() => finish(false)}>Cancel</button><button type="button" class="danger" @click=${() => finish(true)}>${confirmText}</button></div></div>`,
    false,
    "button.cancel",
  );
}
