// Studies (the researcher's): the list, and a new study from its JSON definition (the one
// POST /api/studies and `swarmatlas study create FILE.json` take).

import { html, render, type TemplateResult } from "lit-html";
import type { StudyCreate, StudyPublic } from "../api/client";
import { formatDate } from "../lib/format";
import { routePath, type Route } from "../lib/router";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";
import { studyDetailView } from "./studyDetail";

/** A study to start from: two conditions, counterbalanced, a questionnaire after each. */
export const TEMPLATE: StudyCreate = {
  name: "Pilot study",
  instructions:
    "# Find interesting swarms\n\nEach swarm is 24 simple robots of two kinds (red and green). **Save** every behaviour you find interesting and give it a name.\n\n- Use the same name for the same behaviour.\n- Press **Finish this part** when you are done.",
  order: "counterbalanced",
  conditions: [
    {
      mode: "swarm-chemistry",
      budget: { generations: 20, minutes: 10 },
      questionnaire: {
        items: [
          { kind: "likert", id: "ease", text: "How easy was it to find interesting behaviours?", scale: 7, low: "very hard", high: "very easy" },
          { kind: "free-text", id: "comments", text: "Anything you would like to tell us?" },
        ],
      },
    },
    {
      mode: "hil-ns",
      budget: { generations: 15, minutes: 10 },
      questionnaire: {
        items: [
          { kind: "likert", id: "ease", text: "How easy was it to find interesting behaviours?", scale: 7, low: "very hard", high: "very easy" },
          { kind: "free-text", id: "comments", text: "Anything you would like to tell us?" },
        ],
      },
    },
  ],
  labels: [],
  own_suggestions: false,
  show_gallery: false,
};

function studyRow(s: StudyPublic): TemplateResult {
  const conditions = s.conditions.map((c) => c.title).join(", ");
  return html`<tr>
    <td><a href=${routePath("studies", s.id)}>${s.name}</a></td>
    <td>${conditions}<div class="muted small">${s.order}</div></td>
    <td>${s.finished} / ${s.participants}</td>
    <td>${formatDate(s.created_at)}</td>
  </tr>`;
}

interface StudiesState {
  studies: readonly StudyPublic[] | null;
  /** Why the definition was refused ("" when it was not). */
  message: string;
  creating: boolean;
}

function studiesTemplate(st: StudiesState, submit: (e: SubmitEvent) => void): TemplateResult {
  const list =
    st.studies === null
      ? html`<p class="muted">Loading the studies…</p>`
      : !st.studies.length
        ? html`<p class="muted">No studies yet.</p>`
        : html`<table class="sessions" data-testid="studies-table">
            <thead><tr><th>Study</th><th>Conditions</th><th>Finished</th><th>Created</th></tr></thead>
            <tbody>${[...st.studies].reverse().map(studyRow)}</tbody>
          </table>`;
  return html`<div class="screen-head"><h1>Studies</h1><p class="intro">Run a user study: each participant gets a link, works only on their own sessions, and the results and the export are here.</p></div>
    <div class="studies-layout">
      <section class="panel"><h2>All studies</h2><div>${list}</div></section>
      <form class="panel" aria-label="New study" @submit=${submit}>
        <h2>New study</h2>
        <p class="intro">The definition: instructions (Markdown, shown before each part), conditions (a mode, its session options (a capability model among them, e.g. <code>"model": "three-types"</code>; the paper's when left out), a budget of generations, pages or minutes, an optional questionnaire), the order (fixed, or counterbalanced by a Latin square) and the labels participants start with. The same JSON works with <code>swarmatlas study create FILE.json</code>.</p>
        <textarea class="study-json" rows="22" spellcheck="false" aria-label="Study definition (JSON)" .defaultValue=${JSON.stringify(TEMPLATE, null, 2)}></textarea>
        <p class="field-error" role="alert">${st.message}</p>
        <div class="actions"><button type="submit" class="primary" ?disabled=${st.creating}>Create study</button></div>
      </form>
    </div>`;
}

function studiesList(ctx: AppContext): View {
  const el = h("div", { class: "screen studies" });
  let state: StudiesState = { studies: null, message: "", creating: false };
  const update = (patch: Partial<StudiesState>): void => {
    state = { ...state, ...patch };
    render(studiesTemplate(state, submit), el);
  };
  const create = async (body: StudyCreate): Promise<void> => {
    update({ message: "", creating: true });
    try {
      const s = await ctx.api.createStudy(body);
      ctx.navigate(routePath("studies", s.id));
    } catch (err) {
      update({ message: (err as Error).message });
      ctx.notify.error(err, "Could not create the study");
    } finally {
      update({ creating: false });
    }
  };
  const submit = (e: SubmitEvent): void => {
    e.preventDefault();
    const text = el.querySelector<HTMLTextAreaElement>("textarea.study-json")!;
    try {
      void create(JSON.parse(text.value) as StudyCreate);
    } catch (err) {
      update({ message: `The definition is not valid JSON: ${(err as Error).message}` });
    }
  };
  update({});
  void ctx.api
    .studies()
    .then((studies) => update({ studies }))
    .catch((e: unknown) => ctx.notify.error(e, "Listing the studies"));
  return { el };
}

export function studiesView(ctx: AppContext, route: Route): View {
  return route.id === null ? studiesList(ctx) : studyDetailView(ctx, route.id);
}
