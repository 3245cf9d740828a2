// The label picker's logic: filter a taxonomy's labels by what was typed, offer a new label.

export interface LabelOption {
  label: string;
  /** True for the "create this label" option (the typed text is not a label yet). */
  isNew: boolean;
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

/** The options to show: matching labels, plus a new label when the text matches none exactly. */
export function labelOptions(labels: readonly string[], query: string): LabelOption[] {
  const text = normaliseLabel(query);
  const out: LabelOption[] = filterLabels(labels, text).map((label) => ({ label, isNew: false }));
  const exact = labels.some((l) => l.toLowerCase() === text.toLowerCase());
  if (text && !exact) out.push({ label: text, isNew: true });
  return out;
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
