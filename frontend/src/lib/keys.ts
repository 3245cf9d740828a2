// Keyboard shortcuts: which key does what on a screen, ignoring keys typed into fields.

export interface KeyLike {
  key: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  altKey?: boolean;
  /** Tag name of the event target (e.g. "INPUT"), upper-case; "" when unknown. */
  targetTag?: string;
  targetEditable?: boolean;
}

export interface Shortcut {
  /** Keys as KeyboardEvent.key values, compared case-insensitively for letters. */
  keys: string[];
  action: string;
  /** What the on-screen hint says, e.g. "1-8" for a range. */
  hint?: string;
  description: string;
}

const TYPING_TAGS = new Set(["INPUT", "TEXTAREA", "SELECT"]);

export function isTyping(e: KeyLike): boolean {
  return Boolean(e.targetEditable) || TYPING_TAGS.has((e.targetTag ?? "").toUpperCase());
}

/** The action bound to this key press, or null (modifier chords and typing never match). */
export function matchShortcut(e: KeyLike, shortcuts: readonly Shortcut[]): string | null {
  if (e.ctrlKey || e.metaKey || e.altKey || isTyping(e)) return null;
  const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  for (const s of shortcuts) {
    if (s.keys.some((k) => (k.length === 1 ? k.toLowerCase() : k) === key)) return s.action;
  }
  return null;
}

/** Shortcuts "1".."n" bound to ``${prefix}:${i}`` (0-based i), shown as one hint "1-n". */
export function digitShortcuts(n: number, prefix: string, description: string): Shortcut[] {
  return Array.from({ length: n }, (_, i) => ({
    keys: [String(i + 1)],
    action: `${prefix}:${i}`,
    hint: i === 0 ? `1-${n}` : undefined,
    description,
  }));
}

/** Parse an action like "toggle:3" into ["toggle", 3]; plain actions give [name, null]. */
export function parseAction(action: string): [string, number | null] {
  const m = /^([a-z-]+):(\d+)$/.exec(action);
  return m ? [m[1], Number(m[2])] : [action, null];
}
