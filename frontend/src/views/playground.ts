// Playground: choose a capability model (the paper's by default), edit its genes (sliders per
// type and sensor state, the agents per type, angle genes; or the paper's notation), seed,
// agents and steps; simulate; see the GIF, the legend and behaviour vectors; save to a taxonomy.
// One state object (the editor's in lib/playgroundState.ts), one lit-html template. The URL is
// the run's link (lib/shareLink.ts, with model=): a link opens the run as it was, under its
// model, and the URL follows every edit (replaced, not pushed).

import { html, nothing, render, type TemplateResult } from "lit-html";
import type { SimulationPublic } from "../api/client";
import { fetchModels, type ModelsPublic, type ModelSummary } from "../api/models";
import { AGNOSTIC_NAMES, formatNumber } from "../lib/format";
import { EXAMPLE_GENOME, parseGenome } from "../lib/genome";
import { definitionSummary } from "../lib/modelDefinition";
import { findModel, layoutOf, PAPER, PAPER_SUMMARY, summaryOf, withModel } from "../lib/models";
import { editor, slid, typed, withLayout, withServerRunSize, type EditorState } from "../lib/playgroundState";
import type { ServerOptions } from "../lib/sessionOptions";
import { formLink, linkPath, PAPER_LINK_MODEL, readLink, type LinkModel, type LinkProblem, type LinkRules, type RunLink } from "../lib/shareLink";
import { controllerEditor } from "../ui/controllerEditor";
import { legend } from "../ui/legend";
import { modelPicker, type ModelList } from "../ui/modelPicker";
import { shortcutBar, type AppContext, type View } from "../ui/context";
import { animationExport } from "../ui/exports";
import { h } from "../ui/dom";
import { pickLabel } from "../ui/labelPicker";
import { copyLinkButton, linkProblems } from "../ui/share";
import { serverOptions } from "../ui/sessionStart";
import { gif } from "../ui/tile";

const INTRO = "Each controller is the left and right wheel speeds when the sensor sees nothing (0) and when it sees an agent (1); eta is the fraction of type-A agents. Another capability model has its own types, sensor states and split.";

/** What a link may hold on this server: its limits and its playground defaults. */
function linkRules(o: ServerOptions): LinkRules {
  const sim = o.defaults.simulation ?? {};
  const num = (v: unknown, fallback: number) => (typeof v === "number" ? v : fallback);
  return { seed: o.limits.seed, agents: o.limits.agents, steps: o.limits.steps, defaults: { agents: num(sim.n_agents, 24), steps: num(sim.steps, 1200) } };
}

/** The features of a run under any model, when the server gives them: 5 per type, then 5 of
 *  every agent (5 (M + 1) numbers, the whole swarm's the last 5). */
function modelFeatures(res: SimulationPublic, model: ModelSummary): number[] | null {
  const f = res.features;
  return f.length === 5 * (model.n_types + 1) ? f : null;
}

/** The behaviour vectors as a table: agnostic (5) beside type-aware (per type, all). */
function vectorTable(res: SimulationPublic, model: ModelSummary): TemplateResult {
  const f = modelFeatures(res, model);
  if (f && model.n_types !== 2) {
    const cols = [...model.type_letters.map((l) => `type ${l}`), "all"];
    const rows = AGNOSTIC_NAMES.map((name, i) => html`<tr><th>${name}</th>${cols.map((_, c) => html`<td>${formatNumber(f[c * 5 + i])}</td>`)}</tr>`);
    return html`<table class="vectors" aria-label="Behaviour vectors"><thead><tr>${["feature", ...cols].map((c) => html`<th>${c}</th>`)}</tr></thead><tbody>${rows}</tbody></table>`;
  }
  const a = res.aware;
  const rows = AGNOSTIC_NAMES.map((name, i) => html`<tr><th>${name}</th>${[res.agnostic[i], a[i], a[5 + i], a[10 + i]].map((v) => html`<td>${formatNumber(v)}</td>`)}</tr>`);
  return html`<table class="vectors" aria-label="Behaviour vectors"><thead><tr>${["feature", "agnostic", "type A", "type B", "all"].map((c) => html`<th>${c}</th>`)}</tr></thead><tbody>${rows}</tbody></table>`;
}

type Result = { kind: "idle" } | { kind: "running" } | { kind: "failed" } | { kind: "done"; res: SimulationPublic };

interface PlaygroundState {
  editor: EditorState;
  result: Result;
  saving: boolean;
  /** What was wrong with the link that opened the screen. */
  problems: readonly LinkProblem[];
  /** The server's rules for links (null until its options arrive). */
  rules: LinkRules | null;
  /** The capability models (GET /api/models) and the one the editor is under. */
  models: ModelList;
  model: LinkModel;
}

class Playground implements View {
  readonly el = h("div", { class: "screen playground" });
  private state: PlaygroundState;
  private readonly options: Promise<ServerOptions>;
  /** The person edited the form (before the link was read against the server's options). */
  private touched = false;
  private readonly keys = shortcutBar([], [["Enter", "in the genome field: simulate"]]);

  constructor(
    private readonly ctx: AppContext,
    private readonly query: Record<string, string>,
  ) {
    // the run size's defaults and limits are the server's (GET /api/options); a link may set them
    this.state = { editor: editor(this.initialGenome(), query.seed ?? "0", query.agents ?? "", query.steps ?? ""), result: { kind: "idle" }, saving: false, problems: [], rules: null, models: { kind: "loading" }, model: PAPER_LINK_MODEL };
    this.options = serverOptions(ctx.api);
    // a link is read once both are known (a server without GET /api/models runs the paper's only)
    const models = fetchModels().then(
      (value) => (this.update({ models: { kind: "ready", value } }), value),
      (e: unknown) => (this.update({ models: { kind: "failed", why: e instanceof Error ? e.message : String(e) } }), null),
    );
    // a paper link needs no model list (and opens as fast as before); another model's does
    const needsModels = Boolean(query.model) && query.model !== PAPER;
    Promise.all([this.options, needsModels ? models : Promise.resolve(null)])
      .then(([o, m]) => this.openLink(o, m))
      .catch((e: unknown) => ctx.notify.error(e, "Loading the server's options"));
    this.draw();
  }

  /** Read the link against the server's limits and models: a valid run, each bad parameter named. */
  private openLink(o: ServerOptions, models: ModelsPublic | null): void {
    const rules = linkRules(o);
    const { link, problems } = readLink(this.query, rules, models);
    const model: LinkModel = link.layout ? { name: link.model, layout: link.layout, definition: link.definition } : PAPER_LINK_MODEL;
    // an edit made while the server's options loaded stays (the form already showed the link's
    // paper values); only the run size left empty takes the server's defaults
    const kept = this.touched && model === PAPER_LINK_MODEL;
    const st = kept ? this.state.editor : editor(link.genome, String(link.seed), String(link.agents), String(link.steps), model.layout);
    this.update({ rules, problems, model: kept ? this.state.model : model, editor: withServerRunSize(st, o.defaults.simulation ?? {}, o.limits.agents, o.limits.steps) });
    this.followUrl();
    if (kept) return; // the person's edits, not the link's run
    if (this.query.genome && !problems.some((p) => p.param === "genome" || p.param === "model")) void this.run();
  }

  /** The summary of the model the editor is under (its letters and colours). */
  private summary(): ModelSummary {
    const { models: list, model } = this.state;
    if (model.definition) return definitionSummary(model.definition, model.layout);
    return (list.kind === "ready" ? findModel(list.value, model.name) : null) ?? PAPER_SUMMARY;
  }

  /** The picker changed the model: its example genome and N; the seed and steps stay. */
  private chooseModel(name: string): void {
    const list = this.state.models;
    const m = list.kind === "ready" ? findModel(list.value, name) : null;
    const model = m && name !== PAPER ? { name, layout: layoutOf(m) } : PAPER_LINK_MODEL;
    const agents = model === PAPER_LINK_MODEL ? String(this.state.rules?.defaults.agents ?? 24) : "";
    const st = withLayout(model === PAPER_LINK_MODEL ? { ...this.state.editor, agents } : this.state.editor, model.layout, model === PAPER_LINK_MODEL ? [...EXAMPLE_GENOME] : undefined);
    this.touched = true;
    this.update({ model, editor: st, result: { kind: "idle" }, problems: [] });
    this.followUrl();
  }

  /** The run the form shows as a link, or null while a value is not valid. */
  private runLink(): RunLink | null {
    const { editor: st, rules, model } = this.state;
    return rules ? formLink(st.genome, st.seed, st.agents, st.steps, this.query.name ?? "", rules, model) : null;
  }

  /** The URL follows the form: replaced (one history entry however many edits). */
  private followUrl(): void {
    const link = this.runLink();
    if (!link) return;
    const path = linkPath(link);
    if (location.pathname + location.search !== path) history.replaceState(history.state, "", path);
  }

  private update(patch: Partial<PlaygroundState>): void {
    this.state = { ...this.state, ...patch };
    this.draw();
  }

  private edit(step: (st: EditorState) => EditorState): void {
    this.touched = true;
    this.update({ editor: step(this.state.editor) });
    this.followUrl();
  }

  private initialGenome(): number[] {
    // another model's genome is read once the models are known (openLink)
    if (!this.query.genome || (this.query.model && this.query.model !== PAPER)) return [...EXAMPLE_GENOME];
    try {
      return parseGenome(this.query.genome);
    } catch {
      return [...EXAMPLE_GENOME]; // said once the server's limits are known (openLink)
    }
  }

  private draw(): void {
    const title = this.query.name ? `Playground: ${this.query.name}` : "Playground";
    render(
      html`<div class="screen-head"><h1>${title}</h1><p class="intro">${INTRO}</p></div>
        ${linkProblems(this.state.problems, () => this.update({ problems: [] }))}
        <div class="pg-layout">${this.editor(this.state.editor)}<section class="panel"><div class="pg-result">${this.result(this.state.result)}</div></section></div>`,
      this.el,
    );
  }

  private editor(st: EditorState): TemplateResult {
    const running = this.state.result.kind === "running";
    const enter = (e: KeyboardEvent) => {
      if (e.key !== "Enter") return;
      e.preventDefault();
      void this.run();
    };
    const input = (name: "seed" | "agents" | "steps") => (e: Event) => this.edit((x) => ({ ...x, [name]: (e.currentTarget as HTMLInputElement).value }));
    const limits = (l: readonly number[] | null) => (l ? { min: String(l[0]), max: String(l[1]) } : { min: nothing, max: nothing });
    const [agents, steps] = [limits(st.agentLimits), limits(st.stepLimits)];
    const fixedN = this.state.model.name !== PAPER;
    const summary = this.summary();
    return html`<section class="panel">
      ${modelPicker({ id: "pg-model", list: this.state.models, chosen: this.state.model.name, own: this.state.model.definition ? summary : undefined, onChange: (name) => this.chooseModel(name) })}
      <div class="field wide"><label class="field-label" for="genome-text">Genome (paper's notation)</label>
        <input type="text" class="genome-text" id="genome-text" aria-label="Genome" spellcheck="false" .value=${st.text} aria-invalid=${st.textError ? "true" : nothing} @input=${(e: Event) => this.edit((x) => typed(x, (e.currentTarget as HTMLInputElement).value))} @keydown=${enter} />
        <p class="field-error" role="alert">${st.textError}</p></div>
      ${controllerEditor({ st, model: summary, onSlide: (i, value) => this.edit((x) => slid(x, i, value)) })}
      <div class="fields">
        <div class="field"><label class="field-label" for="pg-seed">Seed</label><input type="number" id="pg-seed" min="0" .value=${st.seed} @input=${input("seed")} /></div>
        <div class="field"><label class="field-label" for="pg-agents">Agents</label><input type="number" id="pg-agents" min=${agents.min} max=${agents.max} .value=${st.agents} ?disabled=${fixedN} title=${fixedN ? `set by the model ${this.state.model.name}` : ""} @input=${input("agents")} /></div>
        <div class="field"><label class="field-label" for="pg-steps">Steps</label><input type="number" id="pg-steps" min=${steps.min} max=${steps.max} .value=${st.steps} @input=${input("steps")} /></div>
      </div>
      <div class="actions">
        <button type="button" class="primary" ?disabled=${running} @click=${() => void this.run()}>Simulate</button>
        <button type="button" ?disabled=${running || this.state.saving || this.state.result.kind !== "done"} @click=${() => void this.saveResult()}>Save to taxonomy</button>
        ${copyLinkButton(this.ctx, this.runLink())}
      </div>
      ${this.keys}
    </section>`;
  }

  private result(r: Result): TemplateResult {
    if (r.kind === "idle") return html`<p class="muted">Press Simulate (or Enter in the genome field) to run this swarm.</p>`;
    if (r.kind === "running") return html`<div class="gif placeholder"><span class="spinner"></span><span>Simulating…</span></div>`;
    if (r.kind === "failed") return html`<p class="error-text">The simulation did not run; see the message.</p>`;
    const res = r.res;
    const model = summaryOf(res);
    const counts = res.counts.map((c, t) => `${c} type ${model.type_letters[t] ?? t}`).join(", ");
    const aware = 5 * (model.n_types + 1);
    return html`${gif(res.gif_url, "Animated simulation of this genome", 300)}${legend(model, res.counts)}${animationExport(res.gif_url)}
      <p class="muted">${counts} · seed ${res.seed} · ${res.steps} steps${model.name !== PAPER ? ` · model ${model.name}` : ""}</p>
      <h2 class="sub">Behaviour vectors</h2>
      ${vectorTable(res, model)}
      <p class="muted small">Type-agnostic vector (5) and type-aware vector (${aware} = ${model.type_letters.map((l) => `type ${l}`).join(", ")}, all agents); means of the last 100 ticks.</p>`;
  }

  private async run(): Promise<void> {
    await this.options.catch(() => undefined); // the run size's defaults come with them
    const st = this.state.editor;
    if (st.textError) {
      this.ctx.notify.show(`Fix the genome first: ${st.textError}`, "error");
      return;
    }
    if (this.state.result.kind === "running") return;
    const model = this.state.model;
    const body = withModel({ genome: [...st.genome], seed: Number(st.seed), n_agents: Number(st.agents), steps: Number(st.steps) }, model.definition ?? model.name, model.layout.nAgents);
    this.update({ result: { kind: "running" } });
    let res: SimulationPublic;
    try {
      res = await this.ctx.api.simulate(body);
    } catch (e) {
      this.ctx.notify.error(e, "Simulation failed");
      this.update({ result: { kind: "failed" } });
      return;
    }
    this.update({ result: { kind: "done", res } });
    this.followUrl();
  }

  private async saveResult(): Promise<void> {
    const r = this.state.result;
    const tax = this.ctx.taxonomies.current;
    if (r.kind !== "done" || !tax) {
      this.ctx.notify.show(tax ? "Simulate first, then save." : "Create a taxonomy first (Taxonomy screen).", "error");
      return;
    }
    const res = r.res;
    const picked = await pickLabel({ title: `Save to “${tax.name}”`, labels: tax.labels, imageUrl: res.gif_url, initial: this.query.name ?? "", suggestions: res.suggestions });
    if (!picked) return;
    this.update({ saving: true });
    try {
      const { seed, n_agents, steps } = res;
      const model = this.state.model;
      await this.ctx.api.saveDiscovery(tax.id, withModel({ genome: [...res.genome], seed, n_agents, steps, label: picked.label, note: picked.note }, model.definition ?? model.name, n_agents));
      this.ctx.notify.success(`Saved as “${picked.label}” in ${tax.name}.`);
      await this.ctx.taxonomies.refresh();
    } catch (e) {
      this.ctx.notify.error(e, "Could not save");
    } finally {
      this.update({ saving: false });
    }
  }
}

export function playgroundView(ctx: AppContext, query: Record<string, string>): View {
  return new Playground(ctx, { ...query });
}
