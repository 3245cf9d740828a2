// "Open in swarmsim": a saved discovery's world file for swarmsim 1.2.0 (the authors' simulator),
// downloaded from GET /api/discoveries/{id}/swarmsim (docs/swarmsim.md says how to run it).

import { html, type TemplateResult } from "lit-html";
import { fillPath } from "../api/client";

/** The download URL of a discovery's swarmsim world (YAML, or JSON). */
export function swarmsimUrl(discoveryId: number, format: "yaml" | "json" = "yaml"): string {
  const path = fillPath("/api/discoveries/{discovery_id}/swarmsim", { discovery_id: discoveryId });
  return format === "yaml" ? path : `${path}?format=${format}`;
}

/** A link that downloads the discovery as a swarmsim world file. */
export function swarmsimLink(d: { id: number; seed: number }): TemplateResult {
  const name = `discovery-${d.id}-seed${d.seed}-swarmsim.yaml`;
  return html`<a class="button subtle" href=${swarmsimUrl(d.id)} download=${name} title="Download this run as a swarmsim world file (YAML)" aria-label="Open discovery ${d.id} in swarmsim (download its world file)">swarmsim</a>`;
}
