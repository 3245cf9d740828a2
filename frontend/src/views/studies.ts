// Studies (the researcher's): the list, and a new study from its JSON definition (the one
// POST /api/studies and `swarmatlas study create FILE.json` take).

import type { StudyCreate, StudyPublic } from "../api/client";
import { formatDate } from "../lib/format";
import { routePath, type Route } from "../lib/router";
import type { AppContext, View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { busy } from "../ui/notify";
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

function studyRow(s: StudyPublic): HTMLElement {
  const conditions = s.conditions.map((c) => c.title).join(", ");
  return h(
    "tr",
    {},
    h("td", {}, h("a", { href: routePath("studies", s.id) }, s.name)),
    h("td", {}, conditions, h("div", { class: "muted small" }, s.order)),
    h("td", {}, `${s.finished} / ${s.participants}`),
    h("td", {}, formatDate(s.created_at)),
  );
}

function studiesList(ctx: AppContext): View {
  const list = h("div", {}, h("p", { class: "muted" }, "Loading the studies…"));
  const text = h("textarea", { class: "study-json", rows: 22, spellcheck: "false", "aria-label": "Study definition (JSON)" });
  text.value = JSON.stringify(TEMPLATE, null, 2);
  const message = h("p", { class: "field-error", role: "alert" });
  const create = h("button", { type: "submit", class: "primary" }, "Create study");
  const form = h(
    "form",
    { class: "panel", "aria-label": "New study" },
    h("h2", {}, "New study"),
    h("p", { class: "intro" },
      "The definition: instructions (Markdown, shown before each part), conditions (a mode, its session options, a budget of generations, pages or minutes, an optional questionnaire), the order (fixed, or counterbalanced by a Latin square) and the labels participants start with. The same JSON works with ",
      h("code", {}, "swarmatlas study create FILE.json"), "."),
    text,
    message,
    h("div", { class: "actions" }, create),
  );
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    let body: StudyCreate;
    try {
      body = JSON.parse(text.value) as StudyCreate;
    } catch (err) {
      message.textContent = `The definition is not valid JSON: ${(err as Error).message}`;
      return;
    }
    message.textContent = "";
    void busy([create], ctx.notify, "Could not create the study", async () => {
      try {
        const s = await ctx.api.createStudy(body);
        ctx.navigate(routePath("studies", s.id));
      } catch (err) {
        message.textContent = (err as Error).message;
        throw err;
      }
    });
  });
  void ctx.api
    .studies()
    .then((all) => {
      if (!all.length) return replace(list, h("p", { class: "muted" }, "No studies yet."));
      replace(
        list,
        h("table", { class: "sessions", "data-testid": "studies-table" },
          h("thead", {}, h("tr", {}, h("th", {}, "Study"), h("th", {}, "Conditions"), h("th", {}, "Finished"), h("th", {}, "Created"))),
          h("tbody", {}, [...all].reverse().map(studyRow))),
      );
    })
    .catch((e: unknown) => ctx.notify.error(e, "Listing the studies"));
  const el = h(
    "div",
    { class: "screen studies" },
    h("div", { class: "screen-head" }, h("h1", {}, "Studies"), h("p", { class: "intro" }, "Run a user study: each participant gets a link, works only on their own sessions, and the results and the export are here.")),
    h("div", { class: "studies-layout" }, h("section", { class: "panel" }, h("h2", {}, "All studies"), list), form),
  );
  return { el };
}

export function studiesView(ctx: AppContext, route: Route): View {
  return route.id === null ? studiesList(ctx) : studyDetailView(ctx, route.id);
}
