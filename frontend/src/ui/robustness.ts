// The "Robustness" button of a saved discovery and its heat map (conditions x swarm sizes, the
// share of runs that kept the behaviour; the interval on hover). The report is computed on the
// server's workers, so the screen stays usable while it runs; a stored report comes back at once.

import createClient from "openapi-fetch";
import { html, nothing, render, type TemplateResult } from "lit-html";
import { fillPath, ok, type Schemas } from "../api/client";
import type { paths } from "../api/schema";
import { cellColour, cellTitle, heatMap } from "../lib/robustness";

export type RobustnessPublic = Schemas["RobustnessPublic"];

type PanelState = { kind: "idle" } | { kind: "computing" } | { kind: "ready"; report: RobustnessPublic } | { kind: "failed"; message: string };

const client = createClient<paths>({ baseUrl: typeof location === "undefined" ? "http://localhost" : location.origin });

/** ``POST /api/discoveries/{id}/robustness`` with the default grid (the stored report if any). */
export function computeRobustness(discoveryId: number): Promise<RobustnessPublic> {
  return ok(`POST /api/discoveries/${discoveryId}/robustness`, client.POST("/api/discoveries/{discovery_id}/robustness", { params: { path: { discovery_id: discoveryId } }, body: {} }));
}

export function robustnessExportUrl(discoveryId: number, format: "json" | "csv"): string {
  return `${fillPath("/api/discoveries/{discovery_id}/robustness/export", { discovery_id: discoveryId })}?format=${format}`;
}

function heatTable(report: RobustnessPublic): TemplateResult {
  const map = heatMap(report.conditions);
  return html`<table class="robustness-map" aria-label="Robustness of discovery ${report.discovery_id}">
    <thead><tr><th scope="col">condition</th>${map.sizes.map((n) => html`<th scope="col">N=${n}</th>`)}</tr></thead>
    <tbody>${map.rows.map(
      (row) => html`<tr><th scope="row">${row.label}</th>${row.cells.map((c) =>
        c ? html`<td class="robustness-cell" style="background:${cellColour(c.share)}" title=${cellTitle(c)}>${Math.round(100 * c.share)}</td>` : html`<td></td>`,
      )}</tr>`,
    )}</tbody>
  </table>`;
}

class RobustnessPanel {
  readonly el = document.createElement("div");
  private state: PanelState = { kind: "idle" };

  constructor(private readonly discoveryId: number) {
    this.el.className = "robustness";
    this.draw();
  }

  private set(state: PanelState): void {
    this.state = state;
    this.draw();
  }

  private async compute(): Promise<void> {
    this.set({ kind: "computing" });
    try {
      this.set({ kind: "ready", report: await computeRobustness(this.discoveryId) });
    } catch (e) {
      this.set({ kind: "failed", message: (e as Error).message });
    }
  }

  private body(): TemplateResult | typeof nothing {
    const s = this.state;
    if (s.kind === "computing") return html`<p class="muted small" role="status">Re-running the behaviour over seeds, sizes, noise, gains and delay…</p>`;
    if (s.kind === "failed") return html`<p class="error-text small" role="alert">${s.message}</p>`;
    if (s.kind !== "ready") return nothing;
    const r = s.report;
    return html`<p class="small">Share of runs (%) still showing <strong>${r.judge.label || "its behaviour"}</strong>; hover a cell for its 95 % interval.</p>
      ${heatTable(r)}
      <p class="muted small robustness-judge">${r.judge.reason}.</p>
      <p class="small"><a href=${robustnessExportUrl(this.discoveryId, "json")} download="robustness-${this.discoveryId}.json">JSON</a> · <a href=${robustnessExportUrl(this.discoveryId, "csv")} download="robustness-${this.discoveryId}.csv">CSV</a></p>`;
  }

  private draw(): void {
    const busy = this.state.kind === "computing";
    render(
      html`<button type="button" class="subtle" ?disabled=${busy} aria-label="Robustness of discovery ${this.discoveryId}" @click=${() => void this.compute()}>${busy ? "Computing…" : "Robustness"}</button>${this.body()}`,
      this.el,
    );
  }
}

const panels = new Map<number, RobustnessPanel>();

/** The panel of a discovery: the same element on every redraw of the screen, so a report that
 *  is computing or shown survives the screen's other changes. */
export function robustnessPanel(discoveryId: number): HTMLElement {
  let panel = panels.get(discoveryId);
  if (!panel) {
    panel = new RobustnessPanel(discoveryId);
    panels.set(discoveryId, panel);
  }
  return panel.el;
}
