// The model picker: a <select> of the capability models this server runs (GET /api/models),
// the chosen model's one line and legend. The start forms and the playground embed it; the
// paper's model is the default, and while the list loads (or on a server without it) it is the
// only choice, so a form started then sends exactly the paper's body.

import { html, nothing, type TemplateResult } from "lit-html";
import type { ModelsPublic, ModelSummary } from "../api/models";
import { findModel, modelChoices, modelFacts, PAPER, PAPER_SUMMARY } from "../lib/models";
import { legend } from "./legend";

export type ModelList = { kind: "loading" } | { kind: "failed"; why: string } | { kind: "ready"; value: ModelsPublic };

/** The picker's state (the list and the chosen name) and what to do when the choice changes. */
export interface PickerProps {
  id: string;
  list: ModelList;
  chosen: string;
  onChange: (name: string) => void;
  /** Why the current choice cannot be changed (e.g. a discovery opens only under its model). */
  locked?: string;
  /** The chosen model when it is a user's own (a link's JSON), not in the server's list. */
  own?: ModelSummary;
}

export function modelPicker(p: PickerProps): TemplateResult {
  const models = p.list.kind === "ready" ? p.list.value : null;
  const choices = modelChoices(models);
  if (p.own) choices.push({ value: p.chosen, label: `${p.chosen} — a model of its own (from the link)` });
  const model = findModel(models, p.chosen);
  const summary = p.own ?? model ?? (p.chosen === PAPER ? PAPER_SUMMARY : null);
  const change = (e: Event) => p.onChange((e.currentTarget as HTMLSelectElement).value);
  const note =
    p.list.kind === "loading" ? html`<small>Loading the models…</small>`
    : p.list.kind === "failed" ? html`<small class="error-text">Only the paper's model: this server lists no others (${p.list.why}).</small>`
    : nothing;
  return html`<div class="field wide model-picker" data-testid="model-picker">
    <label class="field-label" for=${p.id}>Capability model</label>
    <select id=${p.id} name="model" .value=${p.chosen} ?disabled=${Boolean(p.locked)} title=${p.locked ?? ""} @change=${change}>
      ${choices.map((c) => html`<option value=${c.value} ?selected=${c.value === p.chosen}>${c.label}</option>`)}
    </select>
    ${summary ? html`<small class="model-facts">${modelFacts(summary)}${p.locked ? html` · ${p.locked}` : nothing}</small>${legend(summary, null, true)}` : nothing}
    ${note}
  </div>`;
}
