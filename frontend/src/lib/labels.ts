// The label picker's logic: filter a taxonomy's labels by what was typed, offer a new label.
import type { Tile } from "../api/client";

export interface LabelOption {
  label: string;
  /** True for the "create this label" option (the typed text is not a label yet). */
  isNew: boolean;
  /** The server suggested it: how likely (0..1), and whether a saved discovery or the paper's gallery says so. */
  suggested?: { confidence: number; source: "taxonomy" | "gallery" };
}

export interface SuggestedLabel {
  label: string;
  confidence: number;
  source: "taxonomy" | "gallery";
}

/** Labels matching ``query``: the exact label first (so typing "Aggregation" + Enter never
 * picks "Aggregation + Disp."), then prefix matches, word starts, substrings (case-insensitive). */
export function filterLabels(labels: readonly string[], query: string): string[] {
  const q = normaliseLabel(query).toLowerCase();
  if (!q) return [...labels];
  const rank = (label: string): number => {
    const l = label.toLowerCase();
    if (l === q) return 0;
    if (l.startsWith(q)) return 1;
    if (l.split(/[\s+\-/]+/).some((w) => w.startsWith(q))) return 2;
    if (l.includes(q)) return 3;
    return -1;
  };
  return labels
    .map((label, index) => ({ label, index, r: rank(label) }))
    .filter((x) => x.r >= 0)
    .sort((a, b) => a.r - b.r || a.index - b.index)
    .map((x) => x.label);
}

/** The options to show: with nothing typed, the suggestions first (most likely first), then the
 * other labels; otherwise the matching labels, plus a new label when the text matches none. */
export function labelOptions(labels: readonly string[], query: string, suggestions: readonly SuggestedLabel[] = []): LabelOption[] {
  const text = normaliseLabel(query);
  const known = (l: string) => labels.some((x) => x.toLowerCase() === l.toLowerCase());
  if (!text && suggestions.length) {
    const first: LabelOption[] = suggestions.map((s) => ({ label: s.label, isNew: !known(s.label), suggested: { confidence: s.confidence, source: s.source } }));
    const taken = new Set(first.map((o) => o.label.toLowerCase()));
    return [...first, ...labels.filter((l) => !taken.has(l.toLowerCase())).map((label) => ({ label, isNew: false }))];
  }
  const out: LabelOption[] = filterLabels(labels, text).map((label) => ({ label, isNew: false }));
  if (text && !known(text)) out.push({ label: text, isNew: true });
  return out;
}

/** "83 %" and where the suggestion comes from, for the picker. */
export function suggestionText(s: { confidence: number; source: "taxonomy" | "gallery" }): string {
  const pct = `${Math.round(s.confidence * 100)} %`;
  return s.source === "gallery" ? `${pct} · paper's gallery` : pct;
}

/** Trim and collapse inner whitespace; labels are compared case-insensitively elsewhere. */
export function normaliseLabel(text: string): string {
  return text.trim().replace(/\s+/g, " ");
}

/** Validation of a new label's text; returns an error sentence or null. */
export function labelError(text: string, maxLength = 80): string | null {
  const t = normaliseLabel(text);
  if (!t) return "a label needs at least one character";
  if (t.length > maxLength) return `a label has at most ${maxLength} characters, this one has ${t.length}`;
  return null;
}

/** Move a highlighted index by ``delta`` through ``n`` options, wrapping around. */
export function moveHighlight(index: number, delta: number, n: number): number {
  if (n <= 0) return -1;
  if (index < 0) return delta > 0 ? 0 : n - 1;
  return (((index + delta) % n) + n) % n;
}

/** ``tiles`` with the suggestions that ``fresh`` carries for the same tiles (the same render key),
 * the others unchanged: how suggestions that arrive after a generation is shown join it. */
export function withSuggestions(tiles: readonly Tile[], fresh: readonly Tile[]): Tile[] {
  const byKey = new Map(fresh.map((t) => [t.key, t.suggestions]));
  return tiles.map((t) => {
    const s = byKey.get(t.key);
    return s === undefined ? t : { ...t, suggestions: s };
  });
}

/** The picker's state: what is typed, which choice is highlighted (-1: none), why a pick was refused. */
export interface PickerState {
  text: string;
  highlight: number;
  message: string;
}

/** The choices for the picker's text, and the highlight kept inside them (the first choice
 *  is highlighted once something is typed, or when the server suggested it). */
export function pickerChoices(labels: readonly string[], suggestions: readonly SuggestedLabel[], st: PickerState): { options: LabelOption[]; highlight: number } {
  const options = labelOptions(labels, st.text, suggestions);
  let highlight = Math.min(st.highlight, options.length - 1);
  if (highlight < 0 && options.length && (st.text.trim() || options[0]?.suggested)) highlight = 0;
  return { options, highlight };
}
