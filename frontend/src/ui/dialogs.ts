// Modal dialogs of our own (window.prompt blocks tests and looks poor): a text prompt and a
// confirmation. While any of them is open, screen shortcuts are paused.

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

/** Ask for one line of text; null when cancelled. */
export function promptText(title: string, initial = "", confirmText = "OK"): Promise<string | null> {
  return new Promise((resolve) => {
    const input = h("input", { type: "text", value: initial, "aria-label": title, class: "picker-input" });
    const ok = h("button", { type: "button", class: "primary" }, confirmText);
    const cancel = h("button", { type: "button" }, "Cancel");
    const dialog = h("dialog", { class: "picker", "aria-label": title }, h("h2", {}, title), input, h("div", { class: "picker-actions" }, h("span", { class: "spacer" }), cancel, ok));
    const close = openModal(dialog);
    const finish = (v: string | null): void => {
      close();
      resolve(v);
    };
    ok.addEventListener("click", () => finish(input.value));
    cancel.addEventListener("click", () => finish(null));
    dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      finish(null);
    });
    dialog.addEventListener("keydown", (e) => {
      if (e.key === "Enter") {
        e.preventDefault();
        finish(input.value);
      }
      e.stopPropagation();
    });
    input.focus();
    input.select();
  });
}

/** A yes/no confirmation; resolves true when confirmed. */
export function confirmDialog(title: string, text: string, confirmText = "Delete"): Promise<boolean> {
  return new Promise((resolve) => {
    const ok = h("button", { type: "button", class: "danger" }, confirmText);
    const cancel = h("button", { type: "button" }, "Cancel");
    const dialog = h("dialog", { class: "picker", "aria-label": title }, h("h2", {}, title), h("p", {}, text), h("div", { class: "picker-actions" }, h("span", { class: "spacer" }), cancel, ok));
    const close = openModal(dialog);
    const finish = (v: boolean): void => {
      close();
      resolve(v);
    };
    ok.addEventListener("click", () => finish(true));
    cancel.addEventListener("click", () => finish(false));
    dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      finish(false);
    });
    dialog.addEventListener("keydown", (e) => e.stopPropagation());
    cancel.focus();
  });
}
