// A participant's study in words and numbers: budgets, time left, the part they are on, and
// the answers of a questionnaire form. Pure functions over the API's types.

import type { BudgetUse, ConditionState, QuestionnairePublic, Stat } from "../api/client";

type Budget = ConditionState["budget"];

/** What a ``generations`` budget counts in ``mode``: Guided's are rounds. */
function generationWord(mode: string): string {
  return mode === "guided" ? "round" : "generation";
}

/** "5 generations, 10 minutes" (what a condition allows); "" when it has no limit. */
export function budgetText(budget: Budget, mode: string): string {
  const parts: string[] = [];
  if (budget.generations != null) parts.push(`${budget.generations} ${generationWord(mode)}${budget.generations === 1 ? "" : "s"}`);
  if (budget.pages != null) parts.push(`${budget.pages} page${budget.pages === 1 ? "" : "s"}`);
  if (budget.minutes != null) parts.push(`${formatMinutes(budget.minutes)}`);
  if (!parts.length) return mode === "hil-ns" ? "until the last generation" : "";
  return parts.join(", ");
}

export function formatMinutes(minutes: number): string {
  if (minutes < 1) return `${Math.round(minutes * 60)} seconds`;
  const whole = Number.isInteger(minutes) ? String(minutes) : minutes.toFixed(1);
  return `${whole} minute${minutes === 1 ? "" : "s"}`;
}

/** "4:07" from seconds (rounded up: a clock that shows 0:00 has run out). */
export function clock(seconds: number): string {
  const s = Math.max(0, Math.ceil(seconds));
  const m = Math.floor(s / 60);
  return `${m}:${String(s % 60).padStart(2, "0")}`;
}

/** Seconds left at ``now`` (ms since the epoch) before the deadline; null without one. */
export function remaining(use: BudgetUse | null | undefined, now: number): number | null {
  if (!use?.deadline) return null;
  return Math.max(0, (Date.parse(use.deadline) - now) / 1000);
}

/** "Generation 2 of 5 · 3:10 left" (what is used of the part in progress; Guided: "Round"). */
export function useText(use: BudgetUse, secondsLeft: number | null, mode = ""): string {
  const parts: string[] = [];
  if (use.generations_used != null) {
    const word = generationWord(mode);
    parts.push(use.generations_limit != null ? `${word} ${use.generations_used} of ${use.generations_limit}` : `${word} ${use.generations_used}`);
  }
  if (use.pages_used != null) parts.push(use.pages_limit != null ? `page ${use.pages_used} of ${use.pages_limit}` : `page ${use.pages_used}`);
  if (secondsLeft != null) parts.push(`${clock(secondsLeft)} left`);
  const text = parts.join(" · ");
  return text ? text[0].toUpperCase() + text.slice(1) : "";
}

export interface AnswerCheck {
  answers: Record<string, number | string>;
  /** The required items without an answer (their texts, to say so). */
  missing: string[];
}

/** The answers to send from a form's raw values (item id -> the chosen value or typed text). */
export function collectAnswers(q: QuestionnairePublic, values: Record<string, string | undefined>): AnswerCheck {
  const answers: Record<string, number | string> = {};
  const missing: string[] = [];
  for (const item of q.items) {
    const raw = (values[item.id] ?? "").trim();
    if (!raw) {
      if (item.required) missing.push(item.text);
      continue;
    }
    if (item.kind === "likert") {
      const n = Number(raw);
      if (Number.isInteger(n) && n >= 1 && n <= item.scale) answers[item.id] = n;
      else if (item.required) missing.push(item.text);
    } else answers[item.id] = raw.slice(0, item.max_length);
  }
  return { answers, missing };
}

/** "1.67 ± 0.33 (n = 3)"; "—" for no data. */
export function statText(s: Stat, digits = 2): string {
  if (s.mean == null) return "—";
  return `${s.mean.toFixed(digits)} ± ${(s.se ?? 0).toFixed(digits)} (n = ${s.n})`;
}

/** "45 s", "12.5 min" (time on task). */
export function durationText(seconds: number | null | undefined): string {
  if (seconds == null || !Number.isFinite(seconds)) return "—";
  return seconds < 120 ? `${Math.round(seconds)} s` : `${(seconds / 60).toFixed(1)} min`;
}

/** Mean ± standard error of durations, in seconds under two minutes, else in minutes. */
export function durationStat(s: Stat): string {
  if (s.mean == null) return "—";
  if (s.mean < 120) return `${s.mean.toFixed(0)} ± ${(s.se ?? 0).toFixed(0)} s (n = ${s.n})`;
  return `${(s.mean / 60).toFixed(1)} ± ${((s.se ?? 0) / 60).toFixed(1)} min (n = ${s.n})`;
}

/** A sentence's first letter in capitals. */
export function sentence(text: string): string {
  return text ? text[0].toUpperCase() + text.slice(1) : text;
}
