// Playground: edit the 9 genes (sliders, or the paper's notation), seed, agents and steps;
// simulate; see the GIF and behaviour vectors; save to a taxonomy.

import type { SimulationPublic } from "../api/client";
import { AGNOSTIC_NAMES, formatNumber } from "../lib/format";
import { agentCounts, EXAMPLE_GENOME, formatGenome, GENE_NAMES, geneDescription, genomeParam, GenomeParseError, parseGenome, toGenome } from "../lib/genome";
import { routePath } from "../lib/router";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { pickLabel } from "../ui/labelPicker";
import { serverOptions } from "../ui/sessionStart";
import type { ServerOptions } from "../lib/sessionOptions";
import { busy } from "../ui/notify";
import { gifImage } from "../ui/tile";

const INTRO = "Each controller is the left and right wheel speeds when the sensor sees nothing (0) and when it sees an agent (1); eta is the fraction of type-A agents.";

function intParam(text: string | undefined, fallback: number): number {
  return text !== undefined && /^\d+$/.test(text) ? Number(text) : fallback;
}

function field(label: string, control: HTMLElement & { id: string }, wide = false): HTMLElement {
  return h("div", { class: `field${wide ? " wide" : ""}` }, h("label", { class: "field-label", for: control.id }, label), control);
}

/** The behaviour vectors as a table: agnostic (5) beside type-aware (A, B, all). */
function vectorTable(res: SimulationPublic): HTMLElement {
  const a = res.aware;
  const rows = AGNOSTIC_NAMES.map((name, i) =>
    h("tr", {}, h("th", {}, name), ...[res.agnostic[i], a[i], a[5 + i], a[10 + i]].map((v) => h("td", {}, formatNumber(v)))),
  );
  const head = h("tr", {}, ...["feature", "agnostic", "type A", "type B", "all"].map((c) => h("th", {}, c)));
  return h("table", { class: "vectors", "aria-label": "Behaviour vectors" }, h("thead", {}, head), h("tbody", {}, rows));
}

class Playground implements View {
  readonly el: HTMLElement;
  private genome: number[];
  private last: SimulationPublic | null = null;
  private readonly text: HTMLInputElement;
  private readonly textError = h("p", { class: "field-error", role: "alert" });
  private readonly sliders: HTMLInputElement[] = [];
  private readonly values: HTMLElement[] = [];
  private readonly counts = h("span", { class: "muted" });
  private readonly seed: HTMLInputElement;
  private readonly agents: HTMLInputElement;
  private readonly steps: HTMLInputElement;
  private readonly options: Promise<ServerOptions>;
  private readonly simulate = h("button", { type: "button", class: "primary", onclick: () => void this.run() }, "Simulate");
  private readonly save = h("button", { type: "button", disabled: true, onclick: () => void this.saveResult() }, "Save to taxonomy");
  private readonly result = h("div", { class: "pg-result" }, h("p", { class: "muted" }, "Press Simulate (or Enter in the genome field) to run this swarm."));

  constructor(
    private readonly ctx: AppContext,
    private readonly query: Record<string, string>,
  ) {
    this.genome = this.initialGenome();
    this.text = h("input", { type: "text", class: "genome-text", id: "genome-text", "aria-label": "Genome", spellcheck: "false", value: formatGenome(this.genome) });
    this.seed = h("input", { type: "number", id: "pg-seed", min: 0, value: String(intParam(query.seed, 0)) });
    // the run size's defaults and limits are the server's (GET /api/options); a link may set them
    this.agents = h("input", { type: "number", id: "pg-agents", value: query.agents ?? "" });
    this.steps = h("input", { type: "number", id: "pg-steps", value: query.steps ?? "" });
    this.options = serverOptions(ctx.api);
    this.options.then((o) => this.applyOptions(o)).catch((e: unknown) => ctx.notify.error(e, "Loading the server's options"));
    this.text.addEventListener("input", () => this.readText());
    this.text.addEventListener("keydown", (e) => {
      if (e.key === "Enter") {
        e.preventDefault();
        void this.run();
      }
    });
    this.agents.addEventListener("input", () => this.sync("sliders"));
    this.el = this.layout();
    this.sync("all");
    if (query.genome && this.text.getAttribute("aria-invalid") !== "true") void this.run();
  }

  private applyOptions(o: ServerOptions): void {
    const d = o.defaults.simulation ?? {};
    for (const [input, name, limit] of [[this.agents, "n_agents", o.limits.agents], [this.steps, "steps", o.limits.steps]] as const) {
      input.min = String(limit[0]);
      input.max = String(limit[1]);
      const value = d[name];
      if (!input.value && typeof value === "number") input.value = String(value);
    }
    this.sync("sliders");
  }

  private initialGenome(): number[] {
    if (!this.query.genome) return [...EXAMPLE_GENOME];
    try {
      return parseGenome(this.query.genome);
    } catch (e) {
      this.ctx.notify.show(`The link's genome is not valid: ${(e as Error).message}`, "error");
      delete this.query.genome;
      return [...EXAMPLE_GENOME];
    }
  }

  private layout(): HTMLElement {
    const genes = h(
      "div",
      { class: "genes" },
      h("div", { class: "gene-group" }, h("h2", { class: "sub-small" }, h("span", { class: "dot dot-a" }), "Type A controller"), [0, 1, 2, 3].map((i) => this.gene(i))),
      h("div", { class: "gene-group" }, h("h2", { class: "sub-small" }, h("span", { class: "dot dot-b" }), "Type B controller"), [4, 5, 6, 7].map((i) => this.gene(i))),
      h("div", { class: "gene-group eta-group" }, h("h2", { class: "sub-small" }, "Population ratio"), this.gene(8), this.counts),
    );
    const editor = h(
      "section",
      { class: "panel" },
      h("div", { class: "field wide" }, h("label", { class: "field-label", for: this.text.id }, "Genome (paper's notation)"), this.text, this.textError),
      genes,
      h("div", { class: "fields" }, field("Seed", this.seed), field("Agents", this.agents), field("Steps", this.steps)),
      h("div", { class: "actions" }, this.simulate, this.save),
      shortcutBar([], [["Enter", "in the genome field: simulate"]]),
    );
    const title = this.query.name ? `Playground: ${this.query.name}` : "Playground";
    return h("div", { class: "screen playground" },
      h("div", { class: "screen-head" }, h("h1", {}, title), h("p", { class: "intro" }, INTRO)),
      h("div", { class: "pg-layout" }, editor, h("section", { class: "panel" }, this.result)));
  }

  private gene(i: number): HTMLElement {
    const isEta = i === 8;
    const s = h("input", { type: "range", id: `gene-${i}`, min: isEta ? 1 : -1, max: isEta ? 23 : 1, step: isEta ? 1 : 0.05, "aria-label": `${GENE_NAMES[i]}: ${geneDescription(i)}` });
    const v = h("output", { for: s.id, class: "gene-value" });
    this.sliders.push(s);
    this.values.push(v);
    s.addEventListener("input", () => {
      this.genome[i] = isEta ? Number(s.value) / 24 : Number(Number(s.value).toFixed(2));
      this.sync("sliders");
    });
    return h("label", { class: "gene", for: s.id, title: geneDescription(i) }, h("span", { class: "gene-name" }, GENE_NAMES[i]), s, v);
  }

  private readText(): void {
    try {
      this.genome = parseGenome(this.text.value);
      this.setTextError("");
      this.sync("text");
    } catch (e) {
      this.setTextError(e instanceof GenomeParseError ? e.message : String(e));
    }
  }

  private setTextError(message: string): void {
    this.textError.textContent = message;
    if (message) this.text.setAttribute("aria-invalid", "true");
    else this.text.removeAttribute("aria-invalid");
  }

  /** Bring sliders, values, text and agent counts in line with the genome. */
  private sync(from: "text" | "sliders" | "all"): void {
    this.genome.forEach((g, i) => {
      if (from !== "sliders") this.sliders[i].value = String(i === 8 ? Math.round(g * 24) : g);
      this.values[i].textContent = i === 8 ? `${formatNumber(g * 24, 2)}/24` : g.toFixed(2);
    });
    if (from !== "text") {
      this.text.value = formatGenome(this.genome);
      this.setTextError("");
    }
    const n = Number(this.agents.value);
    if (!(n >= 2)) {
      this.counts.textContent = "";
      return;
    }
    const [a, b] = agentCounts(this.genome[8], n);
    this.counts.textContent = `${a} type-A (red) and ${b} type-B (green) agents`;
  }

  private async run(): Promise<void> {
    await this.options.catch(() => undefined); // the run size's defaults come with them
    if (this.text.getAttribute("aria-invalid") === "true") {
      this.ctx.notify.show(`Fix the genome first: ${this.textError.textContent}`, "error");
      return;
    }
    const body = { genome: toGenome(this.genome), seed: Number(this.seed.value), n_agents: Number(this.agents.value), steps: Number(this.steps.value) };
    replace(this.result, h("div", { class: "gif placeholder" }, h("span", { class: "spinner" }), h("span", {}, "Simulating…")));
    const res = await busy([this.simulate, this.save], this.ctx.notify, "Simulation failed", () => this.ctx.api.simulate(body));
    if (!res) {
      replace(this.result, h("p", { class: "error-text" }, "The simulation did not run; see the message."));
      return;
    }
    this.last = res;
    this.save.disabled = false;
    const q = { genome: genomeParam(res.genome), seed: String(res.seed), agents: String(res.n_agents), steps: String(res.steps) };
    history.replaceState(null, "", routePath("playground", null, this.query.name ? { ...q, name: this.query.name } : q));
    replace(
      this.result,
      gifImage(res.gif_url, "Animated simulation of this genome", 300),
      h("p", { class: "muted" }, `${res.counts[0]} type A, ${res.counts[1]} type B · seed ${res.seed} · ${res.steps} steps`),
      h("h2", { class: "sub" }, "Behaviour vectors"),
      vectorTable(res),
      h("p", { class: "muted small" }, "Type-agnostic vector (5) and type-aware vector (15 = type A, type B, all agents); means of the last 100 ticks."),
    );
  }

  private async saveResult(): Promise<void> {
    const res = this.last;
    const tax = this.ctx.taxonomies.current;
    if (!res || !tax) {
      this.ctx.notify.show(tax ? "Simulate first, then save." : "Create a taxonomy first (Taxonomy screen).", "error");
      return;
    }
    const picked = await pickLabel({ title: `Save to “${tax.name}”`, labels: tax.labels, imageUrl: res.gif_url, initial: this.query.name ?? "", suggestions: res.suggestions });
    if (!picked) return;
    await busy([this.save], this.ctx.notify, "Could not save", async () => {
      const { seed, n_agents, steps } = res;
      await this.ctx.api.saveDiscovery(tax.id, { genome: toGenome(res.genome), seed, n_agents, steps, label: picked.label, note: picked.note });
      this.ctx.notify.success(`Saved as “${picked.label}” in ${tax.name}.`);
      await this.ctx.taxonomies.refresh();
    });
  }
}

export function playgroundView(ctx: AppContext, query: Record<string, string>): View {
  return new Playground(ctx, { ...query });
}
