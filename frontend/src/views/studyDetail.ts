// One study (the researcher's dashboard): its participants and their progress, new links,
// revoking, the results per condition (distinct behaviours, time on task, decisions per
// minute, agreement) and the export. Refreshes itself while it is open. One state object
// (DashboardState), one lit-html template.

import { html, nothing, render, type TemplateResult } from "lit-html";
import type { ConditionResults, ParticipantLink, ParticipantPublic, StudyPublic, StudyResults } from "../api/client";
import { formatDate, formatNumber } from "../lib/format";
import { durationStat, durationText, statText } from "../lib/study";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";

const REFRESH_MS = 5000;

function stageText(p: ParticipantPublic, study: StudyPublic): string {
  if (p.revoked) return "revoked";
  if (p.stage === "done") return "finished";
  const title = study.conditions[p.order[p.position]]?.title ?? "";
  const what = { instructions: "reading the instructions of", working: "working on", questionnaire: "answering about" }[p.stage];
  return `${what} part ${p.position + 1} (${title})`;
}

function resultsTable(c: ConditionResults): TemplateResult {
  const rows = c.participants.map(
    (p) => html`<tr class=${p.finished ? "" : "muted"}>
      <td>${p.code}</td><td>${p.position + 1}</td><td>${p.distinct_behaviours}</td><td>${p.labels.join(", ") || "—"}</td>
      <td>${durationText(p.time_on_task_s)}</td><td>${formatNumber(p.decisions_per_minute, 1)}</td><td>${p.finished ? "yes" : "not yet"}</td>
    </tr>`,
  );
  const agreement = c.labels.length
    ? html`<ul class="agreement">${c.labels.map((l) => html`<li><strong>${l.label}</strong> — ${l.participants.length} (${Math.round(l.share * 100)}%): ${l.participants.join(", ")}</li>`)}</ul>`
    : html`<p class="muted">No behaviours found yet.</p>`;
  const pairs = c.overlap.length
    ? html`<p class="muted">Mean overlap between participants (Jaccard): ${formatNumber(c.mean_jaccard, 2)} over ${c.overlap.length} pair${c.overlap.length === 1 ? "" : "s"}; ${c.overlap.map((o) => `${o.a}–${o.b}: ${o.shared}/${o.union}`).join(", ")}</p>`
    : nothing;
  return html`<section class="panel study-results" data-testid="results-${c.condition}" aria-label="Results of ${c.title}">
    <h3>${c.title} (${c.mode})<span class="muted"> · ${c.finished} of ${c.started} finished</span></h3>
    <table class="sessions">
      <thead><tr><th>Participant</th><th>Position</th><th>Distinct behaviours</th><th>Labels</th><th>Time on task</th><th>Decisions / min</th><th>Finished</th></tr></thead>
      <tbody>${rows}</tbody>
      <tfoot><tr><th>Mean ± SE</th><td></td><td data-testid="distinct-stat">${statText(c.distinct_behaviours)}</td><td></td><td>${durationStat(c.time_on_task_s)}</td><td>${statText(c.decisions_per_minute)}</td><td></td></tr></tfoot>
    </table>
    <h4>Agreement: who found which behaviour</h4>
    ${agreement}${pairs}
  </section>`;
}

interface DashboardState {
  study: StudyPublic | null;
  people: readonly ParticipantPublic[];
  results: StudyResults | null;
  /** Links made just now (shown once: only a hash of each is kept). */
  links: readonly ParticipantLink[];
  /** The control whose request is in flight ("add", "revoke:3", "link:3"), or null. */
  acting: string | null;
}

class StudyDetail implements View {
  readonly el = h("div", { class: "screen study-detail" });
  private state: DashboardState = { study: null, people: [], results: null, links: [], acting: null };
  private count = "1";
  private timer: number;

  constructor(
    private readonly ctx: AppContext,
    readonly id: number,
  ) {
    this.draw();
    void this.refresh();
    this.timer = window.setInterval(() => void this.refresh(), REFRESH_MS);
  }

  private update(patch: Partial<DashboardState>): void {
    this.state = { ...this.state, ...patch };
    this.draw();
  }

  async refresh(): Promise<void> {
    try {
      const [study, people, results] = await Promise.all([this.ctx.api.study(this.id), this.ctx.api.participants(this.id), this.ctx.api.results(this.id)]);
      this.update({ study, people, results });
    } catch (e) {
      this.ctx.notify.error(e, `Loading study ${this.id}`);
      window.clearInterval(this.timer);
    }
  }

  private draw(): void {
    const { study, results } = this.state;
    const api = this.ctx.api;
    const id = this.id;
    const setCount = (e: Event) => {
      this.count = (e.currentTarget as HTMLInputElement).value;
    };
    render(
      html`<div class="screen-head">${study ? this.head(study) : nothing}</div>
        <section class="panel"><h2>Participants</h2>
          <div class="actions">
            <input type="number" min="1" max="200" value="1" aria-label="How many participants" class="count-input" @input=${setCount} />
            <button type="button" class="primary" ?disabled=${this.state.acting === "add"} @click=${() => void this.add(Number(this.count))}>Add participants</button>
          </div>
          ${this.linksBox()}
          <div data-testid="participants">${study ? this.peopleTable(study) : nothing}</div>
        </section>
        <section class="panel"><h2>Results</h2>
          <div class="actions">
            <a class="button" href=${api.studyExportUrl(id, "csv")} download="study-${id}-decisions.csv">Export CSV (one row per decision)</a>
            <a class="button" href=${api.studyExportUrl(id, "answers-csv")} download="study-${id}-answers.csv">Export answers CSV</a>
            <a class="button" href=${api.studyExportUrl(id, "json")} download="study-${id}.json">Export JSON</a>
          </div>
          <div class="results">${results ? results.conditions.map(resultsTable) : nothing}</div>
        </section>`,
      this.el,
    );
  }

  private head(s: StudyPublic): TemplateResult {
    const conditions = s.conditions.map((c) => `${c.title} (${c.mode})`).join(", ");
    return html`<h1>${s.name}</h1><p class="intro">${s.order === "counterbalanced" ? "Counterbalanced" : "Fixed"} order of ${conditions}. ${s.finished} of ${s.participants} participants finished.</p>`;
  }

  private peopleTable(study: StudyPublic): TemplateResult {
    const people = this.state.people;
    if (!people.length) return html`<p class="muted">No participants yet: add some to get their links.</p>`;
    const row = (p: ParticipantPublic) => html`<tr data-code=${p.code}>
      <td><strong>${p.code}</strong></td>
      <td>${p.order.map((i) => study.conditions[i]?.title ?? String(i)).join(" → ")}</td>
      <td data-testid="progress">${p.done} / ${p.total}</td>
      <td>${stageText(p, study)}</td>
      <td>${p.joined_at ? formatDate(p.joined_at) : "not yet"}</td>
      <td>
        <button type="button" class="subtle" ?disabled=${p.revoked || this.state.acting === `revoke:${p.id}`} @click=${() => void this.revoke(p)}>Revoke</button>
        <button type="button" class="subtle" ?disabled=${this.state.acting === `link:${p.id}`} @click=${() => void this.newLink(p)}>New link</button>
      </td>
    </tr>`;
    return html`<table class="sessions" data-testid="participants-table">
      <thead><tr><th>Code</th><th>Order</th><th>Done</th><th>Now</th><th>Joined</th><th><span class="visually-hidden">Actions</span></th></tr></thead>
      <tbody>${people.map(row)}</tbody>
    </table>`;
  }

  private linksBox(): TemplateResult | typeof nothing {
    const links = this.state.links;
    if (!links.length) return nothing;
    const text = links.map((l) => `${l.code}\t${l.url}`).join("\n");
    const copy = () => void navigator.clipboard?.writeText(text).then(() => this.ctx.notify.success("Copied."));
    return html`<div class="links">
      <p><strong>Hand out these links now: </strong>they are shown once (only a hash of each is kept).</p>
      <textarea readonly rows=${Math.min(10, links.length + 1)} aria-label="New participant links" data-testid="links" .value=${text}></textarea>
      <button type="button" @click=${copy}>Copy</button>
    </div>`;
  }

  /** Run one request with its control waiting; a failure is told, the answer returned. */
  private async act<T>(key: string, doing: string, work: () => Promise<T>): Promise<T | null> {
    this.update({ acting: key });
    try {
      return await work();
    } catch (e) {
      this.ctx.notify.error(e, doing);
      return null;
    } finally {
      this.update({ acting: null });
    }
  }

  private async add(count: number): Promise<void> {
    const links = await this.act("add", "Could not add participants", () => this.ctx.api.addParticipants(this.id, count));
    if (!links) return;
    this.update({ links });
    void this.refresh();
  }

  private async revoke(p: ParticipantPublic): Promise<void> {
    if (!window.confirm(`Revoke the link of ${p.code}? It stops working at once (their work is kept).`)) return;
    if (await this.act(`revoke:${p.id}`, "Could not revoke", () => this.ctx.api.revoke(this.id, p.id))) void this.refresh();
  }

  private async newLink(p: ParticipantPublic): Promise<void> {
    if (!window.confirm(`Make a new link for ${p.code}? Their old link stops working; their work continues.`)) return;
    const link = await this.act(`link:${p.id}`, "Could not make a new link", () => this.ctx.api.newLink(this.id, p.id));
    if (!link) return;
    this.update({ links: [link] });
    void this.refresh();
  }

  destroy(): void {
    window.clearInterval(this.timer);
  }
}

export function studyDetailView(ctx: AppContext, id: number): View {
  return new StudyDetail(ctx, id);
}
