// The label picker: a dialog where typing filters the taxonomy's labels (or names a new one),
// arrows move, Enter confirms, Escape cancels.

import { labelError, labelOptions, moveHighlight, normaliseLabel, suggestionText, type LabelOption, type SuggestedLabel } from "../lib/labels";
import { openModal } from "./dialogs";
import { h, kbd, replace } from "./dom";

export interface PickedLabel {
  label: string;
  isNew: boolean;
  note: string;
}

export interface PickerOptions {
  title: string;
  labels: readonly string[];
  /** Pre-filled text (e.g. the current label when relabelling). */
  initial?: string;
  confirmText?: string;
  withNote?: boolean;
  /** An image shown in the dialog, so the person sees what they label. */
  imageUrl?: string;
  /** The server's suggestions for this behaviour: listed first, the top one selected, so Enter accepts it. */
  suggestions?: readonly SuggestedLabel[];
}

class LabelPicker {
  private readonly input: HTMLInputElement;
  private readonly list = h("ul", { class: "picker-list", id: "picker-list", role: "listbox", "aria-label": "Choices" });
  private readonly message = h("p", { class: "picker-message", role: "alert" });
  private readonly note = h("textarea", { class: "picker-note", rows: 2, placeholder: "Note (optional)", "aria-label": "Note" });
  private readonly dialog: HTMLDialogElement;
  private options: LabelOption[] = [];
  private highlight = -1;
  private close: () => void = () => undefined;

  constructor(
    private readonly opts: PickerOptions,
    private readonly resolve: (v: PickedLabel | null) => void,
  ) {
    this.input = h("input", { type: "text", class: "picker-input", placeholder: "Type to filter, or type a new label", "aria-label": "Label", autocomplete: "off", spellcheck: "false", role: "combobox", "aria-expanded": "true", "aria-controls": "picker-list", value: opts.initial ?? "" });
    const confirm = h("button", { type: "button", class: "primary", onclick: () => this.done() }, opts.confirmText ?? "Save");
    const cancel = h("button", { type: "button", onclick: () => this.finish(null) }, "Cancel");
    const head = h("div", { class: "picker-head" },
      opts.imageUrl ? h("img", { class: "picker-image", src: opts.imageUrl, alt: "" }) : null,
      h("div", {}, h("h2", {}, opts.title), h("p", { class: "muted small" }, "Type to filter the taxonomy's labels, or type a new one.")));
    const hint = h("span", { class: "hint" }, kbd("↑"), kbd("↓"), " choose · ", kbd("Enter"), " confirm · ", kbd("Esc"), " cancel");
    this.dialog = h("dialog", { class: "picker", "aria-label": opts.title },
      head, this.input, this.list, this.message, opts.withNote === false ? null : this.note,
      h("div", { class: "picker-actions" }, hint, cancel, confirm));
    this.input.addEventListener("input", () => {
      this.highlight = -1;
      this.render();
    });
    this.dialog.addEventListener("keydown", (e) => this.key(e));
    this.dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      this.finish(null);
    });
  }

  open(): void {
    this.close = openModal(this.dialog);
    this.render();
    this.input.focus();
    this.input.select();
  }

  private key(e: KeyboardEvent): void {
    if (e.key === "ArrowDown" || e.key === "ArrowUp") {
      e.preventDefault();
      this.highlight = moveHighlight(this.highlight, e.key === "ArrowDown" ? 1 : -1, this.options.length);
      this.render();
    } else if (e.key === "Enter" && e.target !== this.note) {
      e.preventDefault();
      this.done();
    } else if (e.key === "Escape") {
      e.preventDefault();
      this.finish(null);
    }
    e.stopPropagation(); // keys typed here never reach the screen's shortcuts
  }

  private option(o: LabelOption, i: number): HTMLElement {
    const cls = `picker-option${i === this.highlight ? " active" : ""}${o.isNew ? " new" : ""}`;
    const pick = (e: Event): void => {
      e.preventDefault();
      this.highlight = i;
      this.done();
    };
    const text = o.isNew && !o.suggested ? `New label “${o.label}”` : o.label;
    const badge = o.suggested ? h("span", { class: "suggested", title: "suggested: how likely, calibrated on your taxonomy" }, suggestionText(o.suggested)) : null;
    return h("li", { role: "option", id: `picker-option-${i}`, class: `${cls}${o.suggested ? " suggestion" : ""}`, "aria-selected": String(i === this.highlight), onmousedown: pick }, text, badge);
  }

  private render(): void {
    this.options = labelOptions(this.opts.labels, this.input.value, this.opts.suggestions ?? []);
    if (this.highlight >= this.options.length) this.highlight = this.options.length - 1;
    const suggested = Boolean(this.options[0]?.suggested);
    if (this.highlight < 0 && this.options.length && (this.input.value.trim() || suggested)) this.highlight = 0;
    replace(this.list, this.options.map((o, i) => this.option(o, i)));
    if (!this.options.length) this.list.append(h("li", { class: "picker-empty" }, "No labels yet: type one"));
    if (this.highlight >= 0) {
      this.input.setAttribute("aria-activedescendant", `picker-option-${this.highlight}`);
      this.list.children[this.highlight]?.scrollIntoView?.({ block: "nearest" });
    } else this.input.removeAttribute("aria-activedescendant");
    this.message.textContent = "";
  }

  private done(): void {
    const chosen = this.highlight >= 0 ? this.options[this.highlight] : null;
    const text = normaliseLabel(chosen ? chosen.label : this.input.value);
    const err = labelError(text);
    if (err) {
      this.message.textContent = `Choose a label: ${err}.`;
      return;
    }
    const existing = this.opts.labels.find((l) => l.toLowerCase() === text.toLowerCase());
    this.finish({ label: existing ?? text, isNew: existing === undefined, note: this.note.value.trim() });
  }

  private finish(value: PickedLabel | null): void {
    this.close();
    this.resolve(value);
  }
}

/** Open the picker; resolves with the chosen label, or null when cancelled. */
export function pickLabel(opts: PickerOptions): Promise<PickedLabel | null> {
  return new Promise((resolve) => new LabelPicker(opts, resolve).open());
}
