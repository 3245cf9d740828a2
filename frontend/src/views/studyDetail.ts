// One study (the researcher's dashboard): its participants and their progress, new links,
// revoking, the results per condition (distinct behaviours, time on task, decisions per
// minute, agreement) and the export. Refreshes itself while it is open.

import type { ConditionResults, ParticipantLink, ParticipantPublic, StudyPublic, StudyResults } from "../api/client";
import { formatDate, formatNumber } from "../lib/format";
import { durationStat, durationText, statText } from "../lib/study";
import type { AppContext, View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { busy } from "../ui/notify";

const REFRESH_MS = 5000;

function stageText(p: ParticipantPublic, study: StudyPublic): string {
  if (p.revoked) return "revoked";
  if (p.stage === "done") return "finished";
  const title = study.conditions[p.order[p.position]]?.title ?? "";
  const what = { instructions: "reading the instructions of", working: "working on", questionnaire: "answering about" }[p.stage];
  return `${what} part ${p.position + 1} (${title})`;
}

function resultsTable(c: ConditionResults): HTMLElement {
  const rows = c.participants.map((p) =>
    h(
      "tr",
      { class: p.finished ? "" : "muted" },
      h("td", {}, p.code),
      h("td", {}, String(p.position + 1)),
      h("td", {}, String(p.distinct_behaviours)),
      h("td", {}, p.labels.join(", ") || "—"),
      h("td", {}, durationText(p.time_on_task_s)),
      h("td", {}, formatNumber(p.decisions_per_minute, 1)),
      h("td", {}, p.finished ? "yes" : "not yet"),
    ),
  );
  const agreement = c.labels.length
    ? h("ul", { class: "agreement" }, c.labels.map((l) => h("li", {}, h("strong", {}, l.label), ` — ${l.participants.length} (${Math.round(l.share * 100)}%): ${l.participants.join(", ")}`)))
    : h("p", { class: "muted" }, "No behaviours found yet.");
  const pairs = c.overlap.length
    ? h("p", { class: "muted" }, `Mean overlap between participants (Jaccard): ${formatNumber(c.mean_jaccard, 2)} over ${c.overlap.length} pair${c.overlap.length === 1 ? "" : "s"}; `,
        c.overlap.map((o) => `${o.a}–${o.b}: ${o.shared}/${o.union}`).join(", "))
    : null;
  return h(
    "section",
    { class: "panel study-results", "data-testid": `results-${c.condition}`, "aria-label": `Results of ${c.title}` },
    h("h3", {}, `${c.title} (${c.mode})`, h("span", { class: "muted" }, ` · ${c.finished} of ${c.started} finished`)),
    h("table", { class: "sessions" },
      h("thead", {}, h("tr", {}, h("th", {}, "Participant"), h("th", {}, "Position"), h("th", {}, "Distinct behaviours"), h("th", {}, "Labels"), h("th", {}, "Time on task"), h("th", {}, "Decisions / min"), h("th", {}, "Finished"))),
      h("tbody", {}, rows),
      h("tfoot", {}, h("tr", {}, h("th", {}, "Mean ± SE"), h("td", {}), h("td", { "data-testid": "distinct-stat" }, statText(c.distinct_behaviours)), h("td", {}), h("td", {}, durationStat(c.time_on_task_s)), h("td", {}, statText(c.decisions_per_minute)), h("td", {})))),
    h("h4", {}, "Agreement: who found which behaviour"),
    agreement,
    pairs,
  );
}

class StudyDetail implements View {
  readonly el = h("div", { class: "screen study-detail" });
  private readonly head = h("div", { class: "screen-head" });
  private readonly people = h("div", { "data-testid": "participants" });
  private readonly links = h("div", { class: "links", hidden: true });
  private readonly results = h("div", { class: "results" });
  private timer: number;

  constructor(
    private readonly ctx: AppContext,
    readonly id: number,
  ) {
    const count = h("input", { type: "number", min: 1, max: 200, value: "1", "aria-label": "How many participants", class: "count-input" });
    const add = h("button", { type: "button", class: "primary", onclick: () => void this.add(add, Number(count.value)) }, "Add participants");
    const api = ctx.api;
    const exports = h("div", { class: "actions" },
      h("a", { class: "button", href: api.studyExportUrl(id, "csv"), download: `study-${id}-decisions.csv` }, "Export CSV (one row per decision)"),
      h("a", { class: "button", href: api.studyExportUrl(id, "answers-csv"), download: `study-${id}-answers.csv` }, "Export answers CSV"),
      h("a", { class: "button", href: api.studyExportUrl(id, "json"), download: `study-${id}.json` }, "Export JSON"));
    replace(
      this.el,
      this.head,
      h("section", { class: "panel" }, h("h2", {}, "Participants"), h("div", { class: "actions" }, count, add), this.links, this.people),
      h("section", { class: "panel" }, h("h2", {}, "Results"), exports, this.results),
    );
    void this.refresh();
    this.timer = window.setInterval(() => void this.refresh(), REFRESH_MS);
  }

  async refresh(): Promise<void> {
    try {
      const [study, people, results] = await Promise.all([this.ctx.api.study(this.id), this.ctx.api.participants(this.id), this.ctx.api.results(this.id)]);
      this.renderHead(study);
      this.renderPeople(study, people);
      this.renderResults(results);
    } catch (e) {
      this.ctx.notify.error(e, `Loading study ${this.id}`);
      window.clearInterval(this.timer);
    }
  }

  private renderHead(s: StudyPublic): void {
    const conditions = s.conditions.map((c) => `${c.title} (${c.mode})`).join(", ");
    replace(this.head, h("h1", {}, s.name), h("p", { class: "intro" }, `${s.order === "counterbalanced" ? "Counterbalanced" : "Fixed"} order of ${conditions}. ${s.finished} of ${s.participants} participants finished.`));
  }

  private renderPeople(study: StudyPublic, people: ParticipantPublic[]): void {
    if (!people.length) return replace(this.people, h("p", { class: "muted" }, "No participants yet: add some to get their links."));
    const rows = people.map((p) => {
      const revoke = h("button", { type: "button", class: "subtle", disabled: p.revoked, onclick: () => void this.revoke(revoke, p) }, "Revoke");
      const relink = h("button", { type: "button", class: "subtle", onclick: () => void this.newLink(relink, p) }, "New link");
      return h(
        "tr",
        { "data-code": p.code },
        h("td", {}, h("strong", {}, p.code)),
        h("td", {}, p.order.map((i) => study.conditions[i]?.title ?? String(i)).join(" → ")),
        h("td", { "data-testid": "progress" }, `${p.done} / ${p.total}`),
        h("td", {}, stageText(p, study)),
        h("td", {}, p.joined_at ? formatDate(p.joined_at) : "not yet"),
        h("td", {}, revoke, relink),
      );
    });
    replace(
      this.people,
      h("table", { class: "sessions", "data-testid": "participants-table" },
        h("thead", {}, h("tr", {}, h("th", {}, "Code"), h("th", {}, "Order"), h("th", {}, "Done"), h("th", {}, "Now"), h("th", {}, "Joined"), h("th", {}, h("span", { class: "visually-hidden" }, "Actions")))),
        h("tbody", {}, rows)),
    );
  }

  private renderResults(r: StudyResults): void {
    replace(this.results, r.conditions.map(resultsTable));
  }

  private showLinks(links: ParticipantLink[]): void {
    const text = links.map((l) => `${l.code}\t${l.url}`).join("\n");
    const box = h("textarea", { readonly: true, rows: Math.min(10, links.length + 1), "aria-label": "New participant links", "data-testid": "links" });
    box.value = text;
    const copy = h("button", { type: "button", onclick: () => void navigator.clipboard?.writeText(text).then(() => this.ctx.notify.success("Copied.")) }, "Copy");
    this.links.hidden = false;
    replace(this.links, h("p", {}, h("strong", {}, "Hand out these links now: "), "they are shown once (only a hash of each is kept)."), box, copy);
  }

  private async add(button: HTMLButtonElement, count: number): Promise<void> {
    const links = await busy([button], this.ctx.notify, "Could not add participants", () => this.ctx.api.addParticipants(this.id, count));
    if (links) {
      this.showLinks(links);
      void this.refresh();
    }
  }

  private async revoke(button: HTMLButtonElement, p: ParticipantPublic): Promise<void> {
    if (!window.confirm(`Revoke the link of ${p.code}? It stops working at once (their work is kept).`)) return;
    if (await busy([button], this.ctx.notify, "Could not revoke", () => this.ctx.api.revoke(this.id, p.id))) void this.refresh();
  }

  private async newLink(button: HTMLButtonElement, p: ParticipantPublic): Promise<void> {
    if (!window.confirm(`Make a new link for ${p.code}? Their old link stops working; their work continues.`)) return;
    const link = await busy([button], this.ctx.notify, "Could not make a new link", () => this.ctx.api.newLink(this.id, p.id));
    if (link) {
      this.showLinks([link]);
      void this.refresh();
    }
  }

  destroy(): void {
    window.clearInterval(this.timer);
  }
}

export function studyDetailView(ctx: AppContext, id: number): View {
  return new StudyDetail(ctx, id);
}
