// Formatting for people: scores, progress, dates, behaviour vectors, where a discovery came from.

import type { Progress } from "../api/client";
import { screenTitle, type SessionMode } from "./router";

export const AGNOSTIC_NAMES = ["speed", "angular momentum", "radial variance", "scatter", "group rotation"] as const;

/** The 15 type-aware feature names: type A (5), type B (5), all agents (5). */
export const AWARE_NAMES: readonly string[] = ["A", "B", "all"].flatMap((g) => AGNOSTIC_NAMES.map((n) => `${g}: ${n}`));

export function formatNumber(value: number | null | undefined, digits = 3): string {
  if (value === null || value === undefined || !Number.isFinite(value)) return "–";
  if (value !== 0 && Math.abs(value) < 10 ** -digits) return value.toExponential(1);
  return String(Number(value.toFixed(digits)));
}

/** A session's progress (the backend's Progress). */
export type ProgressLike = Progress;

/** "Generation 3 of 50" (1-based for people). */
export function generationText(shown: number, total: number | null | undefined): string {
  return total ? `Generation ${shown + 1} of ${total}` : `Generation ${shown + 1}`;
}

/** How far the search is ahead of the person: "2 generations ready ahead, simulating the next". */
export function aheadText(shown: number, progress: ProgressLike): string {
  const ahead = Math.max(0, progress.generations_done - (shown + 1));
  const total = progress.generations_total;
  const computing =
    progress.phase === "simulating" && (total === null || progress.generations_done < total)
      ? `, simulating generation ${progress.generations_done + 1}`
      : progress.phase === "done"
        ? ", search finished"
        : progress.phase === "waiting"
          ? ", waiting for you"
          : progress.phase === "queued"
            ? `, queued behind ${progress.queue_position ?? 0} other search${progress.queue_position === 1 ? "" : "es"}`
            : "";
  return `${ahead} generation${ahead === 1 ? "" : "s"} ready ahead${computing}`;
}

export function plural(n: number, word: string, many = `${word}s`): string {
  return `${n} ${n === 1 ? word : many}`;
}

/** A readable local date-time (ISO input); falls back to the input when it does not parse. */
export function formatDate(iso: string): string {
  const d = new Date(iso);
  if (Number.isNaN(d.getTime())) return iso;
  const pad = (n: number): string => String(n).padStart(2, "0");
  return `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())} ${pad(d.getHours())}:${pad(d.getMinutes())}`;
}

export interface SourceLike {
  mode: SessionMode | null;
  session_id: number | null;
  generation: number | null;
  tile: number | null;
}

/** Where a discovery came from: "Swarm Chemistry session 3, generation 2, swarm 5" or "Playground". */
export function sourceText(d: SourceLike): string {
  if (d.session_id === null || d.mode === null) return "Playground";
  const parts = [`${screenTitle(d.mode)} session ${d.session_id}`];
  if (d.generation !== null) parts.push(`${d.mode === "hil-rand" ? "page" : "generation"} ${d.generation + 1}`);
  if (d.tile !== null) parts.push(`${d.mode === "automated" ? "cluster" : "swarm"} ${d.tile + 1}`);
  return parts.join(", ");
}

/** What a HIL-NS session shows and learns, for its screen ("" with the paper's options). */
export function learningText(s: { params: Record<string, unknown>; learning?: { metric: string; labels: number; discoveries: number; hidden: number } | null }): string {
  const parts: string[] = [];
  if (s.params.show === "new-to-you") parts.push("Showing what is novel and new to you");
  const l = s.learning;
  if (l) {
    parts.push(l.metric === "nca" ? `novelty in a metric learned from ${l.labels} labels (${l.discoveries} discoveries)` : "novelty as in the paper until 2 labels have 2 discoveries each");
    if (l.hidden) parts.push(`${l.hidden} hidden as like your "Random" ones`);
  }
  const text = parts.join(" · ");
  return text ? text[0].toUpperCase() + text.slice(1) : "";
}

/** A server error body's detail as one sentence. */
export function errorDetail(status: number, body: unknown, fallback: string): string {
  if (body && typeof body === "object" && "detail" in body) {
    const detail = (body as { detail: unknown }).detail;
    if (typeof detail === "string" && detail) return detail;
    if (Array.isArray(detail)) {
      return detail.map((d) => (typeof d === "object" && d && "msg" in d ? String(d.msg) : String(d))).join("; ");
    }
  }
  return fallback || `the server answered ${status}`;
}
