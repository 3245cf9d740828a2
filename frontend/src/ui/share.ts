// Sharing in the browser: a run's link (copy), a malformed link's messages, a discovery's file
// and lineage, a taxonomy's import and report. Templates the playground and taxonomy screens
// embed; the link format is lib/shareLink.ts.

import { html, nothing, type TemplateResult } from "lit-html";
import type { DiscoveryFile, DiscoveryPublic, LineageStep, TaxonomyDetail, TaxonomyImport } from "../api/client";
import { formatDate } from "../lib/format";
import { toGenome } from "../lib/genome";
import { isPaper, summaryLayout, summaryOf } from "../lib/models";
import { linkPath, linkUrl, type LinkProblem, type RunLink } from "../lib/shareLink";
import type { AppContext } from "./context";

/** A discovery's run as a link (its label shown in the playground), under its own model: a
 *  discovery opens only under the model it was saved with. */
export function discoveryLink(d: DiscoveryPublic): RunLink {
  const model = summaryOf(d);
  if (isPaper(model)) return { model: "paper", genome: toGenome(d.genome), seed: d.seed, agents: d.n_agents, steps: d.steps, name: d.label };
  const link: RunLink = { model: model.name, genome: [...d.genome], seed: d.seed, agents: d.n_agents, steps: d.steps, name: d.label, layout: summaryLayout(model) };
  // a user's model is no preset: the link carries its JSON
  if (!model.preset && d.model_definition) link.definition = d.model_definition;
  return link;
}

async function copy(ctx: AppContext, url: string): Promise<void> {
  try {
    await navigator.clipboard.writeText(url);
    ctx.notify.success(`Link copied: ${url}`);
  } catch {
    // no clipboard (a page not served over a secure origin): the link itself, to copy by hand
    ctx.notify.show(`Copy this link: ${url}`, "info", 20000);
  }
}

/** "Copy link" for a run (disabled while the form is mid-edit and there is no valid run). */
export function copyLinkButton(ctx: AppContext, link: RunLink | null, cls = ""): TemplateResult {
  const url = link ? linkUrl(location.origin, link) : "";
  return html`<button type="button" class=${cls} data-link=${url} ?disabled=${!link} @click=${() => void copy(ctx, url)}>Copy link</button>`;
}

/** What was wrong with the link that opened the screen: one line per parameter. */
export function linkProblems(problems: readonly LinkProblem[], dismiss: () => void): TemplateResult | typeof nothing {
  if (!problems.length) return nothing;
  return html`<div class="panel link-problems" role="alert" aria-label="Problems with the link">
    <ul>${problems.map((p) => html`<li data-param=${p.param}>${p.message}</li>`)}</ul>
    <button type="button" class="subtle" @click=${dismiss}>Dismiss</button></div>`;
}

/** "Imported from “T” (host, date)" for the newest step of a lineage; nothing when made here. */
export function lineageText(steps: readonly LineageStep[] | undefined): TemplateResult | typeof nothing {
  const step = steps?.[0];
  if (!step) return nothing;
  const src = step.source;
  const where = [src.host, src.exported_at ? formatDate(src.exported_at) : null].filter(Boolean).join(", ");
  const was = step.original_id != null ? ` (#${step.original_id} there)` : "";
  const earlier = steps.length > 1 ? ` · ${steps.length - 1} earlier import${steps.length > 2 ? "s" : ""}` : "";
  return html`<p class="small lineage" title="imported ${formatDate(step.imported_at)}${step.file ? ` from ${step.file}` : ""}">Imported from “${src.taxonomy_name ?? "a file"}”${where ? ` (${where})` : ""}${was}${earlier}</p>`;
}

/** A discovery card's sharing: open in the playground, copy its link, its file, its lineage. */
export function discoveryShare(ctx: AppContext, d: DiscoveryPublic): TemplateResult {
  const link = discoveryLink(d);
  return html`<a class="button subtle" href=${linkPath(link)}>Playground</a>${copyLinkButton(ctx, link, "subtle")}<a class="button subtle" href=${ctx.api.discoveryExportUrl(d.id)} download="discovery-${d.id}.json">Export</a>${lineageText(d.lineage)}`;
}

async function readFile(input: HTMLInputElement): Promise<{ name: string; data: unknown } | null> {
  const file = input.files?.[0];
  input.value = "";
  if (!file) return null;
  return { name: file.name, data: JSON.parse(await file.text()) as unknown };
}

/** Import a file: a taxonomy export becomes a new taxonomy, a discovery's file joins ``t``. */
async function importFile(ctx: AppContext, t: TaxonomyDetail, input: HTMLInputElement, reload: () => Promise<void>): Promise<void> {
  try {
    const read = await readFile(input);
    if (!read) return;
    const data = read.data as { format?: unknown };
    if (data && data.format === "swarmatlas-discovery") {
      const d = await ctx.api.importDiscovery(t.id, { ...(data as DiscoveryFile), file: read.name });
      ctx.notify.success(`Imported discovery ${d.id} into ${t.name}.`);
      await ctx.taxonomies.refresh();
      await reload();
      return;
    }
    const made = await ctx.api.importTaxonomy({ ...(data as TaxonomyImport), file: read.name });
    ctx.notify.success(`Imported “${made.name}” with ${made.discovery_count} discoveries.`);
    await ctx.taxonomies.refresh();
    ctx.navigate(`/taxonomy/${made.id}`);
  } catch (e) {
    ctx.notify.error(e instanceof SyntaxError ? new Error(`the file is not JSON (${e.message})`) : e, "Could not import");
  }
}

/** The taxonomy's sharing tools: import a file, download the report; where it came from. */
export function taxonomyShare(ctx: AppContext, t: TaxonomyDetail, reload: () => Promise<void>): TemplateResult {
  const pick = (e: Event) => void importFile(ctx, t, e.currentTarget as HTMLInputElement, reload);
  return html`<label class="button" title="a taxonomy export becomes a new taxonomy; a discovery's file joins this one">Import file…<input type="file" class="visually-hidden" accept="application/json,.json" aria-label="Import a taxonomy or discovery file" @change=${pick} /></label>
    <a class="button" href=${ctx.api.reportUrl(t.id, location.origin)} download="taxonomy-${t.id}-report.zip" title="a folder that opens from disk: index.html, GIFs, genomes, the export">Report (zip)</a>
    ${lineageText(t.lineage)}`;
}
