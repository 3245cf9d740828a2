// The start panel of a mode's screen: the mode's options with the paper's defaults, the
// taxonomy to save into (new or existing), and the open sessions of that mode to resume.

import type { Api, SessionState } from "../api/client";
import { formatDate } from "../lib/format";
import { routePath, screenTitle, type SessionMode } from "../lib/router";
import { modeFields, OptionError, paramSummary, sessionBody, type FieldSpec, type ServerOptions } from "../lib/sessionOptions";
import type { AppContext } from "./context";
import { h, replace } from "./dom";
import { busy } from "./notify";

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

function fieldInput(spec: FieldSpec, mode: SessionMode): HTMLElement {
  const id = `${mode}-${spec.name}`;
  const option = (c: NonNullable<FieldSpec["choices"]>[number]) =>
    h("option", { value: c.value, selected: c.value === spec.default, disabled: c.disabled, title: c.reason }, c.label);
  const yesNo = (v: boolean) => h("option", { value: v ? "yes" : "no", selected: v === spec.default }, v ? "yes" : "no");
  const control =
    spec.kind === "select"
      ? h("select", { id, name: spec.name }, (spec.choices ?? []).map(option))
      : spec.kind === "bool"
        ? h("select", { id, name: spec.name }, [yesNo(false), yesNo(true)])
        : h("input", { id, name: spec.name, type: "number", inputmode: "numeric", value: String(spec.default), min: spec.min, max: spec.max, step: 1 });
  return h("div", { class: "field" }, h("label", { class: "field-label", for: id }, spec.label), control, spec.help ? h("small", {}, spec.help) : null);
}

/** The "save discoveries into" choice: an existing taxonomy or a new one named here. */
function taxonomyChooser(ctx: AppContext, mode: SessionMode): { el: HTMLElement; resolve: () => Promise<number> } {
  const select = h("select", { id: `${mode}-taxonomy`, name: "taxonomy" });
  const name = h("input", { id: `${mode}-taxonomy-name`, name: "taxonomy_name", type: "text", placeholder: "Name of the new taxonomy", "aria-label": "New taxonomy name", hidden: true });
  const fill = (): void => {
    const current = ctx.taxonomies.currentId;
    const options = ctx.taxonomies.list.map((t) => h("option", { value: String(t.id), selected: t.id === current }, `${t.name} (${t.discovery_count} saved)`));
    replace(select, options, h("option", { value: NEW_TAXONOMY }, "New taxonomy…"));
    name.hidden = true;
  };
  fill();
  select.addEventListener("change", () => {
    name.hidden = select.value !== NEW_TAXONOMY;
    if (!name.hidden) name.focus();
  });
  const resolve = async (): Promise<number> => {
    if (select.value !== NEW_TAXONOMY) return Number(select.value);
    const text = name.value.trim();
    if (!text) throw new OptionError("Name the new taxonomy, or choose an existing one");
    const t = await ctx.taxonomies.create(text);
    fill(); // a retry after a failed start uses it instead of making another
    return t.id;
  };
  const el = h("div", { class: "field wide" }, h("label", { class: "field-label", for: select.id }, "Save discoveries into"), select, name);
  return { el, resolve };
}

/** The mode's options (the paper's defaults filled in) and the Start button. */
function startForm(ctx: AppContext, mode: SessionMode, options: ServerOptions): HTMLFormElement {
  const fields = modeFields(options)[mode];
  const taxonomy = taxonomyChooser(ctx, mode);
  const start = h("button", { type: "submit", class: "primary" }, `Start ${screenTitle(mode)} session`);
  const main = fields.filter((f) => !f.advanced).map((f) => fieldInput(f, mode));
  const more = fields.filter((f) => f.advanced).map((f) => fieldInput(f, mode));
  const form = h(
    "form",
    { class: "start-form", "aria-label": `Start ${article(screenTitle(mode))} ${screenTitle(mode)} session` },
    h("div", { class: "fields" }, main),
    more.length ? h("details", { class: "more" }, h("summary", {}, "More options"), h("div", { class: "fields" }, more)) : null,
    taxonomy.el,
    h("div", { class: "actions" }, start),
  );
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const values: Record<string, string> = {};
    new FormData(form).forEach((v, k) => {
      values[k] = String(v);
    });
    void busy([start], ctx.notify, "Could not start the session", async () => {
      try {
        sessionBody(mode, values, null, fields); // checks the options before anything is created
        const body = sessionBody(mode, values, await taxonomy.resolve(), fields);
        const s = await ctx.api.createSession(body);
        ctx.taxonomies.currentId = s.taxonomy_id;
        ctx.navigate(routePath(mode, s.id));
      } catch (err) {
        if (!(err instanceof OptionError)) throw err;
        ctx.notify.show(err.message, "error");
      }
    });
  });
  return form;
}

export function sessionStartPanel(ctx: AppContext, mode: SessionMode, intro: string): HTMLElement {
  const resume = h("div", { class: "resume" }, h("p", { class: "muted" }, "Loading sessions…"));
  void ctx.api
    .sessions()
    .then((all) => replace(resume, resumeList(ctx, mode, all.filter((s) => s.mode === mode))))
    .catch((e) => {
      replace(resume, h("p", { class: "error-text" }, "Could not list the sessions."));
      ctx.notify.error(e, "Listing sessions");
    });
  const title = `Start ${article(screenTitle(mode))} ${screenTitle(mode)} session`;
  const form = h("div", { class: "start-form-holder" });
  const load = (): void => {
    replace(form, h("p", { class: "muted" }, "Loading the options…"));
    void serverOptions(ctx.api)
      .then((o) => replace(form, startForm(ctx, mode, o)))
      .catch((e: unknown) => {
        const why = e instanceof Error ? e.message : String(e);
        const again = h("button", { type: "button", onclick: load }, "Try again");
        replace(form, h("p", { class: "error-text", role: "alert" }, `Could not load this server's options (${why}). `, again));
      });
  };
  load();
  return h(
    "div",
    { class: "start" },
    h("section", { class: "panel" }, h("h1", {}, title), h("p", { class: "intro" }, intro), form),
    h("section", { class: "panel" }, h("h2", {}, "Open sessions"), resume),
  );
}

function resumeList(ctx: AppContext, mode: SessionMode, sessions: SessionState[]): HTMLElement {
  if (!sessions.length) return h("p", { class: "muted" }, `No ${screenTitle(mode)} sessions yet.`);
  const rows = [...sessions].sort((a, b) => b.id - a.id);
  return h(
    "table",
    { class: "sessions" },
    h("thead", {}, h("tr", {}, h("th", {}, "Session"), h("th", {}, "Started"), h("th", {}, "Options"), h("th", {}, "Where"), h("th", {}, "Found"), h("th", {}, ""))),
    h(
      "tbody",
      {},
      rows.map((s) => {
        const tax = ctx.taxonomies.byId(s.taxonomy_id);
        const where = s.progress.generations_total ? `${s.generation_number} / ${s.progress.generations_total}` : `${s.generation_number}`;
        const link = h("a", { href: routePath(mode, s.id), class: "button", "aria-label": `Resume session ${s.id}` }, "Resume");
        return h(
          "tr",
          {},
          h("td", {}, `#${s.id} · seed ${s.seed}`),
          h("td", {}, formatDate(s.created_at)),
          h("td", {}, paramSummary(s.mode, s.params), tax ? h("div", { class: "muted" }, `into ${tax.name}`) : null),
          h("td", {}, s.status === "failed" ? h("span", { class: "error-text", title: s.error ?? "" }, "failed") : where),
          h("td", {}, String(s.discovery_count)),
          h("td", {}, link),
        );
      }),
    ),
  );
}
