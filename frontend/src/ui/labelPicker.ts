// The label picker: a dialog where typing filters the taxonomy's labels (or names a new one),
// arrows move, Enter confirms, Escape cancels. One state object (PickerState), one lit-html
// template; the choices and the highlight come from lib/labels.ts's pickerChoices.

import { html, nothing, render, type TemplateResult } from "lit-html";
import { labelError, moveHighlight, normaliseLabel, pickerChoices, suggestionText, type LabelOption, type PickerState, type SuggestedLabel } from "../lib/labels";
import { openModal } from "./dialogs";
import { h } from "./dom";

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
  private readonly dialog: HTMLDialogElement;
  private state: PickerState;
  private options: LabelOption[] = [];
  private close: () => void = () => undefined;

  constructor(
    private readonly opts: PickerOptions,
    private readonly resolve: (v: PickedLabel | null) => void,
  ) {
    this.state = { text: opts.initial ?? "", highlight: -1, message: "" };
    this.dialog = h("dialog", { class: "picker", "aria-label": opts.title });
    this.dialog.addEventListener("keydown", (e) => this.key(e));
    this.dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      this.finish(null);
    });
  }

  open(): void {
    this.close = openModal(this.dialog);
    this.update({});
    const input = this.input();
    input.focus();
    input.select();
  }

  private input(): HTMLInputElement {
    return this.dialog.querySelector<HTMLInputElement>("input.picker-input")!;
  }

  private update(patch: Partial<PickerState>): void {
    const next = { ...this.state, ...patch };
    const { options, highlight } = pickerChoices(this.opts.labels, this.opts.suggestions ?? [], next);
    this.options = options;
    this.state = { ...next, highlight };
    render(this.template(), this.dialog);
    if (highlight >= 0) this.dialog.querySelector(`#picker-option-${highlight}`)?.scrollIntoView?.({ block: "nearest" });
  }

  private template(): TemplateResult {
    const { opts, state } = this;
    const typed = (e: Event) => this.update({ text: (e.currentTarget as HTMLInputElement).value, highlight: -1, message: "" });
    const hint = html`<span class="hint"><kbd>↑</kbd><kbd>↓</kbd> choose · <kbd>Enter</kbd> confirm · <kbd>Esc</kbd> cancel</span>`;
    return html`<div class="picker-head">
        ${opts.imageUrl ? html`<img class="picker-image" src=${opts.imageUrl} alt="" />` : nothing}
        <div><h2>${opts.title}</h2><p class="muted small">Type to filter the taxonomy's labels, or type a new one.</p></div>
      </div>
      <input type="text" class="picker-input" placeholder="Type to filter, or type a new label" aria-label="Label" autocomplete="off" spellcheck="false" role="combobox" aria-expanded="true" aria-controls="picker-list"
        aria-activedescendant=${state.highlight >= 0 ? `picker-option-${state.highlight}` : nothing} .value=${state.text} @input=${typed} />
      <ul class="picker-list" id="picker-list" role="listbox" aria-label="Choices">
        ${this.options.length ? this.options.map((o, i) => this.option(o, i)) : html`<li class="picker-empty">No labels yet: type one</li>`}
      </ul>
      <p class="picker-message" role="alert">${state.message}</p>
      ${opts.withNote === false ? nothing : html`<textarea class="picker-note" rows="2" placeholder="Note (optional)" aria-label="Note"></textarea>`}
      <div class="picker-actions">${hint}<button type="button" @click=${() => this.finish(null)}>Cancel</button><button type="button" class="primary" @click=${() => this.done()}>${opts.confirmText ?? "Save"}</button></div>`;
  }

  private key(e: KeyboardEvent): void {
    if (e.key === "ArrowDown" || e.key === "ArrowUp") {
      e.preventDefault();
      this.update({ highlight: moveHighlight(this.state.highlight, e.key === "ArrowDown" ? 1 : -1, this.options.length), message: "" });
    } else if (e.key === "Enter" && !(e.target instanceof HTMLTextAreaElement)) {
      e.preventDefault();
      this.done();
    } else if (e.key === "Escape") {
      e.preventDefault();
      this.finish(null);
    }
    e.stopPropagation(); // keys typed here never reach the screen's shortcuts
  }

  private option(o: LabelOption, i: number): TemplateResult {
    const active = i === this.state.highlight;
    const pick = (e: Event): void => {
      e.preventDefault();
      this.state = { ...this.state, highlight: i };
      this.done();
    };
    const text = o.isNew && !o.suggested ? `New label “${o.label}”` : o.label;
    return html`<li role="option" id="picker-option-${i}" class="picker-option${active ? " active" : ""}${o.isNew ? " new" : ""}${o.suggested ? " suggestion" : ""}" aria-selected=${String(active)} @mousedown=${pick}>
      ${text}${o.suggested ? html`<span class="suggested" title="suggested: how likely, calibrated on your taxonomy">${suggestionText(o.suggested)}</span>` : nothing}
    </li>`;
  }

  private done(): void {
    const chosen = this.state.highlight >= 0 ? this.options[this.state.highlight] : null;
    const text = normaliseLabel(chosen ? chosen.label : this.state.text);
    const err = labelError(text);
    if (err) {
      this.update({ message: `Choose a label: ${err}.` });
      return;
    }
    const existing = this.opts.labels.find((l) => l.toLowerCase() === text.toLowerCase());
    const note = this.dialog.querySelector<HTMLTextAreaElement>("textarea.picker-note")?.value.trim() ?? "";
    this.finish({ label: existing ?? text, isNew: existing === undefined, note });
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
