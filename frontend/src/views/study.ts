// A participant's study: the instructions before each part, the part's session screen (the same
// screens as the app's, without any way to other screens), how much of its budget is used, the
// questionnaire after it, and a closing page. Everything comes from GET /api/me, so closing the
// browser and opening the link again resumes exactly where the participant was. One state
// object (StudyState), one lit-html template; the part's session screen is embedded as it is.

import { html, nothing, render, type TemplateResult } from "lit-html";
import { ApiError, type ConditionState, type GalleryItem, type ParticipantState, type QuestionnairePublic } from "../api/client";
import type { Route } from "../lib/router";
import { budgetText, collectAnswers, remaining, sentence, useText } from "../lib/study";
import type { AppContext, View } from "../ui/context";
import { h } from "../ui/dom";
import { markdown } from "../ui/markdown";
import { SessionLink } from "../ui/session";
import { gif } from "../ui/tile";
import { chemistryView } from "./chemistry";
import { guidedView } from "./guided";
import { hilNsView } from "./hilns";
import { hilRandView } from "./hilrand";

const POLL_MS = 3000;

function sessionScreen(ctx: AppContext, c: ConditionState): View {
  const route: Route = { view: c.mode, id: c.session_id, query: {}, path: `/study` };
  if (c.mode === "hil-ns") return hilNsView(ctx, route);
  if (c.mode === "swarm-chemistry") return chemistryView(ctx, route);
  if (c.mode === "guided") return guidedView(ctx, route);
  return hilRandView(ctx, route);
}

/** What the study screen shows beside the participant's state from GET /api/me. */
interface StudyState {
  me: ParticipantState | null;
  /** The link stopped working (revoked, or the login ended): why. */
  closed: string | null;
  /** Why the questionnaire was not sent ("" when it was not refused). */
  answerMessage: string;
  /** The request in flight ("begin", "finish", "answer"), or null. */
  acting: string | null;
  gallery: readonly GalleryItem[] | null;
}

export class StudyScreen implements View {
  readonly el = h("div", { class: "study-root" });
  private state: StudyState = { me: null, closed: null, answerMessage: "", acting: null, gallery: null };
  private shown = ""; // stage:position:session of what the body shows
  private inner: View | null = null;
  private instructionsText: HTMLElement | null = null;
  private timer: number | null = null;
  private poll: number | null = null;
  private stopped = false;

  constructor(private readonly ctx: AppContext) {
    this.timer = window.setInterval(() => this.tick(), 1000);
    // while a part runs, its budget is followed (the session screens move it on)
    this.poll = window.setInterval(() => {
      if (this.state.me?.stage === "working") void this.refresh();
    }, POLL_MS);
    this.draw();
    void this.refresh();
  }

  /** The current state (for the end-to-end tests). */
  get current(): ParticipantState | null {
    return this.state.me;
  }

  private update(patch: Partial<StudyState>): void {
    this.state = { ...this.state, ...patch };
    this.draw();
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
        this.update({ closed: e.message });
        return;
      }
      this.ctx.notify.error(e, "Loading your study");
    }
  }

  private show(me: ParticipantState): void {
    const key = `${me.stage}:${me.position}:${me.current?.session_id ?? ""}`;
    if (key !== this.shown) {
      this.shown = key;
      this.inner?.destroy?.();
      this.inner = null;
      this.instructionsText = me.instructions ? markdown(me.instructions) : null;
      window.scrollTo(0, 0);
      if (me.stage === "working" && me.current) {
        this.inner = sessionScreen(this.ctx, me.current);
        // every move of the session (a generation made, a page turned) may use the budget
        if (this.inner.link instanceof SessionLink) this.inner.link.subscribe(() => void this.refresh());
      }
      this.update({ me, answerMessage: "" });
    } else this.update({ me });
    this.tick();
  }

  private draw(): void {
    const { me, closed } = this.state;
    const body = closed !== null ? this.closedNotice(closed) : me ? this.body(me) : nothing;
    render(
      html`<div class="screen study" data-testid="study" data-stage=${me?.stage ?? nothing} data-position=${me ? String(me.position) : nothing}>
        <div class="study-head">${me ? this.head(me) : nothing}</div>
        <div class="study-body">${body}</div>
      </div>`,
      this.el,
    );
  }

  private body(me: ParticipantState): TemplateResult | typeof nothing {
    if (me.stage === "instructions" && me.current) return this.instructions(me, me.current);
    if (me.stage === "working" && this.inner) return html`${this.bar(me)}${this.inner.el}${this.galleryBox(me)}`;
    if (me.stage === "questionnaire" && me.questionnaire) return this.questionnaire(me, me.questionnaire);
    if (me.stage === "done") return this.closing(me);
    return nothing;
  }

  private head(me: ParticipantState): TemplateResult {
    const step = (c: ParticipantState["conditions"][number]) =>
      html`<li class="study-step ${c.status}" aria-current=${c.status === "current" ? "step" : nothing}>${c.position + 1}. ${c.title}${c.status === "done" ? " ✓" : ""}</li>`;
    return html`<div class="study-title"><h1>${me.study_name}</h1><span class="muted">Participant ${me.code}</span></div>
      <ol class="study-steps" aria-label="Your progress through the study" data-testid="study-progress">${me.conditions.map(step)}</ol>`;
  }

  /** The budget line, the countdown and, when the time is up, the move on. */
  private bar(me: ParticipantState): TemplateResult {
    const use = me.use;
    const left = use ? remaining(use, Date.now()) : null;
    const reached = Boolean(use && (use.reached || left === 0));
    const text = use ? `Part ${me.position + 1} of ${me.total}: ${me.current?.title ?? ""} · ${useText(use, left, me.current?.mode ?? "")}` : "";
    const note = reached ? `${sentence(use?.why ?? "the time of this part is over")}. Save what you like, then continue.` : "";
    return html`<div class="study-bar panel${reached ? " reached" : ""}" role="status" data-testid="study-bar">
      <span data-testid="budget">${text}</span><span class="study-note">${note}</span><span class="spacer"></span>
      <button type="button" class=${reached ? "primary" : ""} ?disabled=${this.state.acting === "finish"} @click=${() => void this.finish()}>${reached ? "Continue" : "Finish this part"}</button>
    </div>`;
  }

  /** Once a second while a part runs: the countdown, and the move on when the time is up. */
  private tick(): void {
    const me = this.state.me;
    if (!me || me.stage !== "working" || !me.use) return;
    this.draw();
    if (remaining(me.use, Date.now()) === 0 && this.state.acting !== "finish") void this.finish();
  }

  private instructions(me: ParticipantState, c: ConditionState): TemplateResult {
    const allowed = budgetText(c.budget, c.mode);
    return html`<section class="panel study-instructions" data-testid="instructions">
      <h2>Part ${me.position + 1} of ${me.total}: ${c.title}</h2>
      ${this.instructionsText ?? nothing}
      ${allowed ? html`<p class="study-budget">In this part you have ${allowed}.</p>` : nothing}
      <div class="actions"><button type="button" class="primary" ?disabled=${this.state.acting === "begin"} @click=${() => void this.act("begin", "Could not begin", () => this.ctx.api.begin())}>Begin part ${me.position + 1}</button></div>
    </section>`;
  }

  /** One request that moves the study on; its answer is shown, a failure is told. */
  private async act(key: string, doing: string, work: () => Promise<ParticipantState>): Promise<void> {
    if (this.state.acting === key) return;
    this.update({ acting: key });
    let next: ParticipantState | null = null;
    try {
      next = await work();
    } catch (e) {
      this.ctx.notify.error(e, doing);
    } finally {
      this.update({ acting: null });
    }
    if (next) this.show(next);
  }

  private finish(): Promise<void> {
    return this.act("finish", "Could not finish this part", () => this.ctx.api.finish());
  }

  private questionnaire(me: ParticipantState, q: QuestionnairePublic): TemplateResult {
    const item = (it: QuestionnairePublic["items"][number]) => {
      const legend = html`<legend>${it.text}${it.required ? nothing : html`<span class="muted"> (optional)</span>`}</legend>`;
      if (it.kind === "likert") {
        const options = Array.from({ length: it.scale }, (_, i) => {
          const id = `q-${it.id}-${i + 1}`;
          return html`<span class="likert-option"><input type="radio" id=${id} name=${it.id} value=${String(i + 1)} /><label for=${id}>${i + 1}</label></span>`;
        });
        return html`<fieldset class="likert">${legend}<div class="likert-scale">${it.low ? html`<span class="muted">${it.low}</span>` : nothing}${options}${it.high ? html`<span class="muted">${it.high}</span>` : nothing}</div></fieldset>`;
      }
      return html`<fieldset class="free-text">${legend}<textarea name=${it.id} rows="3" maxlength=${it.max_length ?? nothing} aria-label=${it.text}></textarea></fieldset>`;
    };
    const submit = (e: SubmitEvent) => {
      e.preventDefault();
      const values: Record<string, string> = {};
      new FormData(e.currentTarget as HTMLFormElement).forEach((v, k) => {
        values[k] = String(v);
      });
      const { answers, missing } = collectAnswers(q, values);
      this.update({ answerMessage: missing.length ? `Please answer: ${missing.join("; ")}` : "" });
      if (!missing.length) void this.act("answer", "Could not send the answers", () => this.ctx.api.answer(answers));
    };
    return html`<form class="panel study-questionnaire" aria-label="Questionnaire" data-testid="questionnaire" @submit=${submit}>
      <h2>About part ${me.position + 1}: ${me.current?.title ?? ""}</h2>
      ${q.items.map(item)}
      <p class="field-error" role="alert">${this.state.answerMessage}</p>
      <div class="actions"><button type="submit" class="primary" ?disabled=${this.state.acting === "answer"}>Send answers</button></div>
    </form>`;
  }

  private closing(me: ParticipantState): TemplateResult {
    return html`<section class="panel study-done" data-testid="study-done">
      <h2>Thank you!</h2>
      <p>You have finished the study “${me.study_name}”. You may close this page.</p>
      <p class="muted">Your participant code: <strong>${me.code}</strong></p>
    </section>`;
  }

  private closedNotice(why: string): TemplateResult {
    return html`<section class="panel study-done" role="alert"><h2>This link no longer opens the study</h2><p>${why}</p><p class="muted">Ask the researcher for a new link.</p></section>`;
  }

  /** The paper's behaviours, for reference, when the study shows them (loaded when opened). */
  private galleryBox(me: ParticipantState): TemplateResult | typeof nothing {
    if (!me.show_gallery) return nothing;
    const toggled = (e: Event) => {
      if (!(e.currentTarget as HTMLDetailsElement).open || this.state.gallery) return;
      void this.ctx.api
        .gallery()
        .then((gallery) => this.update({ gallery }))
        .catch((err: unknown) => this.ctx.notify.error(err, "Loading the gallery"));
    };
    const cards = (this.state.gallery ?? []).map((b) => html`<article class="card" aria-label=${b.name}>${gif(b.gif_url, b.name)}<div class="card-body"><h3>${b.name}</h3><p>${b.description}</p></div></article>`);
    return html`<details class="panel study-gallery" @toggle=${toggled}><summary>The paper's 23 behaviours (for reference)</summary><div class="gallery-grid">${cards}</div></details>`;
  }

  destroy(): void {
    if (this.timer !== null) window.clearInterval(this.timer);
    if (this.poll !== null) window.clearInterval(this.poll);
    this.inner?.destroy?.();
  }
}
