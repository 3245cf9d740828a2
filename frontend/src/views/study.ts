// A participant's study: the instructions before each part, the part's session screen (the same
// screens as the app's, without any way to other screens), how much of its budget is used, the
// questionnaire after it, and a closing page. Everything comes from GET /api/me, so closing the
// browser and opening the link again resumes exactly where the participant was.

import { ApiError, type ConditionState, type GalleryItem, type ParticipantState, type QuestionnairePublic } from "../api/client";
import type { Route } from "../lib/router";
import { budgetText, collectAnswers, remaining, sentence, useText } from "../lib/study";
import type { AppContext, View } from "../ui/context";
import { h, replace } from "../ui/dom";
import { markdown } from "../ui/markdown";
import { SessionLink } from "../ui/session";
import { busy } from "../ui/notify";
import { gifImage } from "../ui/tile";
import { chemistryView } from "./chemistry";
import { hilNsView } from "./hilns";
import { hilRandView } from "./hilrand";

const POLL_MS = 3000;

function sessionScreen(ctx: AppContext, c: ConditionState): View {
  const route: Route = { view: c.mode, id: c.session_id, query: {}, path: `/study` };
  if (c.mode === "hil-ns") return hilNsView(ctx, route);
  if (c.mode === "swarm-chemistry") return chemistryView(ctx, route);
  return hilRandView(ctx, route);
}

export class StudyScreen implements View {
  readonly el = h("div", { class: "screen study", "data-testid": "study" });
  private readonly head = h("div", { class: "study-head" });
  private readonly body = h("div", { class: "study-body" });
  private state: ParticipantState | null = null;
  private shown = ""; // stage:position:session of what the body shows
  private inner: View | null = null;
  private readonly bar = h("div", { class: "study-bar panel", role: "status", "data-testid": "study-bar" });
  private readonly barText = h("span", { "data-testid": "budget" });
  private readonly barNote = h("span", { class: "study-note" });
  private readonly finishButton = h("button", { type: "button", onclick: () => void this.finish() }, "Finish this part");
  private timer: number | null = null;
  private poll: number | null = null;
  private finishing = false;
  private stopped = false;

  constructor(private readonly ctx: AppContext) {
    replace(this.el, this.head, this.body);
    replace(this.bar, this.barText, this.barNote, h("span", { class: "spacer" }), this.finishButton);
    this.timer = window.setInterval(() => this.tick(), 1000);
    // while a part runs, its budget is followed (the session screens move it on)
    this.poll = window.setInterval(() => {
      if (this.state?.stage === "working") void this.refresh();
    }, POLL_MS);
    void this.refresh();
  }

  /** The current state (for the end-to-end tests). */
  get current(): ParticipantState | null {
    return this.state;
  }

  async refresh(): Promise<void> {
    if (this.stopped) return;
    try {
      this.show(await this.ctx.api.me());
    } catch (e) {
      if (e instanceof ApiError && e.status === 401) {
        // the link was revoked (or the login ended): say so once, and stop asking
        this.stopped = true;
        this.destroy();
        replace(this.body, h("section", { class: "panel study-done", role: "alert" }, h("h2", {}, "This link no longer opens the study"), h("p", {}, e.message), h("p", { class: "muted" }, "Ask the researcher for a new link.")));
        return;
      }
      this.ctx.notify.error(e, "Loading your study");
    }
  }

  private show(s: ParticipantState): void {
    this.state = s;
    this.renderHead(s);
    const key = `${s.stage}:${s.position}:${s.current?.session_id ?? ""}`;
    if (key !== this.shown) {
      this.shown = key;
      this.inner?.destroy?.();
      this.inner = null;
      window.scrollTo(0, 0);
      if (s.stage === "instructions") replace(this.body, this.instructions(s));
      else if (s.stage === "working" && s.current) {
        this.inner = sessionScreen(this.ctx, s.current);
        // every move of the session (a generation made, a page turned) may use the budget
        if (this.inner.link instanceof SessionLink) this.inner.link.subscribe(() => void this.refresh());
        replace(this.body, this.bar, this.inner.el, this.gallery(s));
      } else if (s.stage === "questionnaire" && s.questionnaire) replace(this.body, this.questionnaire(s, s.questionnaire));
      else replace(this.body, this.closing(s));
      this.el.dataset.stage = s.stage;
      this.el.dataset.position = String(s.position);
    }
    this.tick();
  }

  private renderHead(s: ParticipantState): void {
    const steps = s.conditions.map((c) =>
      h("li", { class: `study-step ${c.status}`, "aria-current": c.status === "current" ? "step" : undefined }, `${c.position + 1}. ${c.title}`, c.status === "done" ? " ✓" : ""),
    );
    replace(
      this.head,
      h("div", { class: "study-title" }, h("h1", {}, s.study_name), h("span", { class: "muted" }, `Participant ${s.code}`)),
      h("ol", { class: "study-steps", "aria-label": "Your progress through the study", "data-testid": "study-progress" }, steps),
    );
  }

  /** The budget line, the countdown and, when the time is up, the move on. */
  private tick(): void {
    const s = this.state;
    if (!s || s.stage !== "working" || !s.use) return;
    const left = remaining(s.use, Date.now());
    this.barText.textContent = `Part ${s.position + 1} of ${s.total}: ${s.current?.title ?? ""} · ${useText(s.use, left)}`;
    const reached = s.use.reached || left === 0;
    this.barNote.textContent = reached ? `${sentence(s.use.why ?? "the time of this part is over")}. Save what you like, then continue.` : "";
    this.bar.classList.toggle("reached", reached);
    this.finishButton.textContent = reached ? "Continue" : "Finish this part";
    this.finishButton.className = reached ? "primary" : "";
    if (left === 0 && !this.finishing) void this.finish();
  }

  private instructions(s: ParticipantState): HTMLElement {
    const c = s.current!;
    const allowed = budgetText(c.budget, c.mode);
    const begin = h("button", { type: "button", class: "primary", onclick: () => void this.begin(begin) }, `Begin part ${s.position + 1}`);
    return h(
      "section",
      { class: "panel study-instructions", "data-testid": "instructions" },
      h("h2", {}, `Part ${s.position + 1} of ${s.total}: ${c.title}`),
      s.instructions ? markdown(s.instructions) : null,
      allowed ? h("p", { class: "study-budget" }, `In this part you have ${allowed}.`) : null,
      h("div", { class: "actions" }, begin),
    );
  }

  private async begin(button: HTMLButtonElement): Promise<void> {
    const s = await busy([button], this.ctx.notify, "Could not begin", () => this.ctx.api.begin());
    if (s) this.show(s);
  }

  private async finish(): Promise<void> {
    if (this.finishing) return;
    this.finishing = true;
    try {
      const s = await busy([this.finishButton], this.ctx.notify, "Could not finish this part", () => this.ctx.api.finish());
      if (s) this.show(s);
    } finally {
      this.finishing = false;
    }
  }

  private questionnaire(s: ParticipantState, q: QuestionnairePublic): HTMLElement {
    const message = h("p", { class: "field-error", role: "alert" });
    const submit = h("button", { type: "submit", class: "primary" }, "Send answers");
    const items = q.items.map((item) => {
      const legend = h("legend", {}, item.text, item.required ? null : h("span", { class: "muted" }, " (optional)"));
      if (item.kind === "likert") {
        const options = Array.from({ length: item.scale }, (_, i) => {
          const value = String(i + 1);
          const id = `q-${item.id}-${value}`;
          return h("span", { class: "likert-option" }, h("input", { type: "radio", id, name: item.id, value }), h("label", { for: id }, value));
        });
        return h("fieldset", { class: "likert" }, legend, h("div", { class: "likert-scale" }, item.low ? h("span", { class: "muted" }, item.low) : null, options, item.high ? h("span", { class: "muted" }, item.high) : null));
      }
      return h("fieldset", { class: "free-text" }, legend, h("textarea", { name: item.id, rows: 3, maxlength: item.max_length, "aria-label": item.text }));
    });
    const form = h("form", { class: "panel study-questionnaire", "aria-label": "Questionnaire", "data-testid": "questionnaire" },
      h("h2", {}, `About part ${s.position + 1}: ${s.current?.title ?? ""}`), items, message, h("div", { class: "actions" }, submit));
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      const values: Record<string, string> = {};
      new FormData(form).forEach((v, k) => {
        values[k] = String(v);
      });
      const { answers, missing } = collectAnswers(q, values);
      message.textContent = missing.length ? `Please answer: ${missing.join("; ")}` : "";
      if (missing.length) return;
      void busy([submit], this.ctx.notify, "Could not send the answers", () => this.ctx.api.answer(answers)).then((next) => {
        if (next) this.show(next);
      });
    });
    return form;
  }

  private closing(s: ParticipantState): HTMLElement {
    return h(
      "section",
      { class: "panel study-done", "data-testid": "study-done" },
      h("h2", {}, "Thank you!"),
      h("p", {}, `You have finished the study “${s.study_name}”. You may close this page.`),
      h("p", { class: "muted" }, "Your participant code: ", h("strong", {}, s.code)),
    );
  }

  /** The paper's behaviours, for reference, when the study shows them. */
  private gallery(s: ParticipantState): HTMLElement | null {
    if (!s.show_gallery) return null;
    const grid = h("div", { class: "gallery-grid" });
    const box = h("details", { class: "panel study-gallery" }, h("summary", {}, "The paper's 23 behaviours (for reference)"), grid);
    box.addEventListener("toggle", () => {
      if (!box.open || grid.childElementCount) return;
      void this.ctx.api.gallery().then((items: GalleryItem[]) =>
        replace(grid, items.map((b) => h("article", { class: "card", "aria-label": b.name }, gifImage(b.gif_url, b.name), h("div", { class: "card-body" }, h("h3", {}, b.name), h("p", {}, b.description))))),
      ).catch((e: unknown) => this.ctx.notify.error(e, "Loading the gallery"));
    });
    return box;
  }

  destroy(): void {
    if (this.timer !== null) window.clearInterval(this.timer);
    if (this.poll !== null) window.clearInterval(this.poll);
    this.inner?.destroy?.();
  }
}
