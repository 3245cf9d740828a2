// The start panel of a mode's screen: the mode's options with the paper's defaults, the
// taxonomy to save into (new or existing), and the open sessions of that mode to resume.
// One state object (StartState) and one lit-html template, as on the session screens.

import { html, nothing, render, type TemplateResult } from "lit-html";
import type { Api, SessionState } from "../api/client";
import { formatDate } from "../lib/format";
import { routePath, screenTitle, type SessionMode } from "../lib/router";
import { modeFields, OptionError, paramSummary, sessionBody, type FieldSpec, type ServerOptions } from "../lib/sessionOptions";
import { fetchModels, type ModelPublic } from "../api/models";
import { fieldsForModel, findModel, PAPER, withModel } from "../lib/models";
import type { AppContext } from "./context";
import { h } from "./dom";
import { modelPicker, type ModelList } from "./modelPicker";

const NEW_TAXONOMY = "new";

function article(word: string): string {
  return /^[AEIOU]/.test(word) ? "an" : "a";
}

// One request per page load; a failure is not kept, so the next form asks again.
let optionsRequest: Promise<ServerOptions> | null = null;

/** The server's options (GET /api/options), fetched once. */
export function serverOptions(api: Api): Promise<ServerOptions> {
  optionsRequest ??= api.options().catch((e: unknown) => {
    optionsRequest = null;
    throw e;
  });
  return optionsRequest;
}

type Loaded<T> = { kind: "loading" } | { kind: "failed"; why: string } | { kind: "ready"; value: T };

interface StartState {
  fields: Loaded<FieldSpec[]>;
  sessions: Loaded<SessionState[]>;
  /** The "save into" choice: a taxonomy id, or NEW_TAXONOMY. */
  taxonomy: string;
  starting: boolean;
  /** The capability models (GET /api/models) and the chosen one (the paper's by default). */
  models: ModelList;
  model: string;
}

function fieldInput(spec: FieldSpec, mode: SessionMode): TemplateResult {
  const id = `${mode}-${spec.name}`;
  const control =
    spec.kind === "select"
      ? html`<select id=${id} name=${spec.name}>${(spec.choices ?? []).map((c) => html`<option value=${c.value} ?selected=${c.value === spec.default} ?disabled=${Boolean(c.disabled)} title=${c.reason ?? ""}>${c.label}</option>`)}</select>`
      : spec.kind === "bool" && spec.checkbox
        ? html`<input id=${id} name=${spec.name} type="checkbox" value="yes" ?checked=${spec.default === true} />`
        : spec.kind === "bool"
        ? html`<select id=${id} name=${spec.name}>${[false, true].map((v) => html`<option value=${v ? "yes" : "no"} ?selected=${v === spec.default}>${v ? "yes" : "no"}</option>`)}</select>`
        : html`<input id=${id} name=${spec.name} type="number" inputmode="numeric" value=${String(spec.default)} min=${spec.min ?? nothing} max=${spec.max ?? nothing} step="1" />`;
  return html`<div class="field"><label class="field-label" for=${id}>${spec.label}</label>${control}${spec.help ? html`<small>${spec.help}</small>` : nothing}</div>`;
}

class StartPanel {
  readonly el = h("div", { class: "start" });
  private state: StartState;

  constructor(
    private readonly ctx: AppContext,
    private readonly mode: SessionMode,
    private readonly intro: string,
  ) {
    this.state = { fields: { kind: "loading" }, sessions: { kind: "loading" }, taxonomy: String(ctx.taxonomies.currentId ?? NEW_TAXONOMY), starting: false, models: { kind: "loading" }, model: PAPER };
    this.draw();
    void ctx.api
      .sessions()
      .then((all) => this.update({ sessions: { kind: "ready", value: all.filter((s) => s.mode === mode) } }))
      .catch((e: unknown) => {
        this.update({ sessions: { kind: "failed", why: String(e) } });
        ctx.notify.error(e, "Listing sessions");
      });
    this.loadOptions();
    fetchModels()
      .then((value) => this.update({ models: { kind: "ready", value } }))
      .catch((e: unknown) => this.update({ models: { kind: "failed", why: e instanceof Error ? e.message : String(e) } }));
  }

  private chosenModel(): ModelPublic | null {
    const list = this.state.models;
    return list.kind === "ready" ? findModel(list.value, this.state.model) : null;
  }

  /** The mode's fields under the chosen model (representations it cannot use disabled). */
  private modelFields(fields: FieldSpec[]): FieldSpec[] {
    return fieldsForModel(fields, this.chosenModel());
  }

  private update(patch: Partial<StartState>): void {
    this.state = { ...this.state, ...patch };
    this.draw();
  }

  private draw(): void {
    const title = `Start ${article(screenTitle(this.mode))} ${screenTitle(this.mode)} session`;
    render(
      html`<section class="panel"><h1>${title}</h1><p class="intro">${this.intro}</p><div class="start-form-holder">${this.form(title)}</div></section>
        <section class="panel"><h2>Open sessions</h2><div class="resume">${this.resume()}</div></section>`,
      this.el,
    );
  }

  private loadOptions(): void {
    this.update({ fields: { kind: "loading" } });
    serverOptions(this.ctx.api)
      .then((o) => this.update({ fields: { kind: "ready", value: modeFields(o)[this.mode] } }))
      .catch((e: unknown) => this.update({ fields: { kind: "failed", why: e instanceof Error ? e.message : String(e) } }));
  }

  /** The mode's options (the paper's defaults filled in) and the Start button. */
  private form(title: string): TemplateResult {
    const f = this.state.fields;
    if (f.kind === "loading") return html`<p class="muted">Loading the options…</p>`;
    if (f.kind === "failed") return html`<p class="error-text" role="alert">Could not load this server's options (${f.why}). <button type="button" @click=${() => this.loadOptions()}>Try again</button></p>`;
    const fields = this.modelFields(f.value);
    const main = fields.filter((x) => !x.advanced);
    const more = fields.filter((x) => x.advanced);
    const picker = modelPicker({ id: `${this.mode}-model`, list: this.state.models, chosen: this.state.model, onChange: (model) => this.update({ model }) });
    return html`<form class="start-form" aria-label=${title} @submit=${(e: SubmitEvent) => this.submit(e, fields)}>
      ${picker}
      <div class="fields">${main.map((x) => fieldInput(x, this.mode))}</div>
      ${more.length ? html`<details class="more"><summary>More options</summary><div class="fields">${more.map((x) => fieldInput(x, this.mode))}</div></details>` : nothing}
      ${this.taxonomyChooser()}
      <div class="actions"><button type="submit" class="primary" ?disabled=${this.state.starting}>Start ${screenTitle(this.mode)} session</button></div>
    </form>`;
  }

  /** The "save discoveries into" choice: an existing taxonomy or a new one named here. */
  private taxonomyChooser(): TemplateResult {
    const id = `${this.mode}-taxonomy`;
    const chosen = this.state.taxonomy;
    const change = (e: Event) => {
      const value = (e.currentTarget as HTMLSelectElement).value;
      this.update({ taxonomy: value });
      if (value === NEW_TAXONOMY) this.el.querySelector<HTMLInputElement>(`#${id}-name`)?.focus();
    };
    return html`<div class="field wide">
      <label class="field-label" for=${id}>Save discoveries into</label>
      <select id=${id} name="taxonomy" .value=${chosen} @change=${change}>
        ${this.ctx.taxonomies.list.map((t) => html`<option value=${String(t.id)} ?selected=${String(t.id) === chosen}>${t.name} (${t.discovery_count} saved)</option>`)}
        <option value=${NEW_TAXONOMY} ?selected=${chosen === NEW_TAXONOMY}>New taxonomy…</option>
      </select>
      <input id="${id}-name" name="taxonomy_name" type="text" placeholder="Name of the new taxonomy" aria-label="New taxonomy name" ?hidden=${chosen !== NEW_TAXONOMY} />
    </div>`;
  }

  /** The taxonomy to save into: the chosen one, or a new one made now. */
  private async taxonomyId(values: Record<string, string>): Promise<number> {
    if (this.state.taxonomy !== NEW_TAXONOMY) return Number(this.state.taxonomy);
    const text = (values.taxonomy_name ?? "").trim();
    if (!text) throw new OptionError("Name the new taxonomy, or choose an existing one");
    const t = await this.ctx.taxonomies.create(text);
    this.update({ taxonomy: String(t.id) }); // a retry after a failed start uses it instead of making another
    return t.id;
  }

  private submit(e: SubmitEvent, fields: FieldSpec[]): void {
    e.preventDefault();
    if (this.state.starting) return;
    const values: Record<string, string> = {};
    new FormData(e.currentTarget as HTMLFormElement).forEach((v, k) => {
      values[k] = String(v);
    });
    void this.start(values, fields);
  }

  private async start(values: Record<string, string>, fields: FieldSpec[]): Promise<void> {
    this.update({ starting: true });
    try {
      sessionBody(this.mode, values, null, fields); // checks the options before anything is created
      const body = withModel(sessionBody(this.mode, values, await this.taxonomyId(values), fields), this.state.model, this.chosenModel()?.n_agents);
      const s = await this.ctx.api.createSession(body);
      this.ctx.taxonomies.currentId = s.taxonomy_id;
      this.ctx.navigate(routePath(this.mode, s.id));
    } catch (err) {
      if (err instanceof OptionError) this.ctx.notify.show(err.message, "error");
      else this.ctx.notify.error(err, "Could not start the session");
    } finally {
      this.update({ starting: false });
    }
  }

  private resume(): TemplateResult {
    const r = this.state.sessions;
    if (r.kind === "loading") return html`<p class="muted">Loading sessions…</p>`;
    if (r.kind === "failed") return html`<p class="error-text">Could not list the sessions.</p>`;
    if (!r.value.length) return html`<p class="muted">No ${screenTitle(this.mode)} sessions yet.</p>`;
    const rows = [...r.value].sort((a, b) => b.id - a.id);
    return html`<table class="sessions">
      <thead><tr><th>Session</th><th>Started</th><th>Options</th><th>Where</th><th>Found</th><th><span class="visually-hidden">Resume</span></th></tr></thead>
      <tbody>${rows.map((s) => this.row(s))}</tbody>
    </table>`;
  }

  private row(s: SessionState): TemplateResult {
    const tax = this.ctx.taxonomies.byId(s.taxonomy_id);
    const where = s.progress.generations_total ? `${s.generation_number} / ${s.progress.generations_total}` : `${s.generation_number}`;
    return html`<tr>
      <td>#${s.id} · seed ${s.seed}</td>
      <td>${formatDate(s.created_at)}</td>
      <td>${paramSummary(s.mode, s.params)}${tax ? html`<div class="muted">into ${tax.name}</div>` : nothing}</td>
      <td>${s.status === "failed" ? html`<span class="error-text" title=${s.error ?? ""}>failed</span>` : where}</td>
      <td>${s.discovery_count}</td>
      <td><a href=${routePath(this.mode, s.id)} class="button" aria-label="Resume session ${s.id}">Resume</a></td>
    </tr>`;
  }
}

export function sessionStartPanel(ctx: AppContext, mode: SessionMode, intro: string): HTMLElement {
  return new StartPanel(ctx, mode, intro).el;
}
