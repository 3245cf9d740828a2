// The legend of a run's colours: one swatch per behaviour type (its letter, its colour, its
// agents where known), from the payload's model summary. Shown on every tile, session screen,
// discovery and in the playground, so that three types show three named colours.

import { html, type TemplateResult } from "lit-html";
import type { ModelSummary } from "../api/models";
import { legendEntries, runCounts, summaryOf } from "../lib/models";

/** The legend of ``model`` (``counts``: agents per type, when known). */
export function legend(model: ModelSummary, counts?: readonly number[] | null, compact = false): TemplateResult {
  const entries = legendEntries(model, counts);
  const title = `Colours of the model ${model.name}`;
  return html`<ul class="legend${compact ? " compact" : ""}" aria-label=${title} title=${title} data-testid="legend" data-model=${model.name}>
    ${entries.map((e) => html`<li class="legend-entry" data-type=${e.letter} data-colour=${e.colour}><span class="swatch" style="background:${e.colour}" aria-hidden="true"></span><span>type ${e.letter}${e.count === null ? "" : html` <span class="muted">(${e.count})</span>`}</span></li>`)}
  </ul>`;
}

/** A run's legend: its model (its own ``model``, else ``owner``'s: the session a tile belongs
 *  to; else the paper's) and its counts per type from its genome. */
export function runLegend(run: { genome?: readonly number[] | null; n_agents?: number }, owner?: unknown, compact = true): TemplateResult {
  const model = summaryOf("model" in run ? run : owner);
  return legend(model, runCounts(run.genome, model, run.n_agents), compact);
}
