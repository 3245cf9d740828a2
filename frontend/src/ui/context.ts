// What every screen gets: the API client, messages, the taxonomies, navigation and shortcuts.

import { api as defaultApi, type Api, type TaxonomyPublic } from "../api/client";
import { matchShortcut, type Shortcut } from "../lib/keys";
import { h, kbd } from "./dom";
import { modalOpen } from "./dialogs";
import { Notifier } from "./notify";

export interface View {
  el: HTMLElement;
  destroy?: () => void;
  /** Session screens expose their connection and map (used by the end-to-end tests). */
  link?: unknown;
  map?: unknown;
}

const TAXONOMY_KEY = "swarmatlas.taxonomy";

/** The taxonomies and which one is current (remembered in localStorage). A participant's
 *  store holds their own taxonomy only (``only``): they may not list the others. */
export class TaxonomyStore {
  list: TaxonomyPublic[] = [];
  private listeners = new Set<() => void>();

  constructor(
    private readonly api: Api,
    private readonly only: number | null = null,
  ) {}

  get currentId(): number | null {
    const stored = Number(localStorage.getItem(TAXONOMY_KEY));
    if (this.list.some((t) => t.id === stored)) return stored;
    return this.list[0]?.id ?? null;
  }

  set currentId(id: number | null) {
    if (id === null) localStorage.removeItem(TAXONOMY_KEY);
    else localStorage.setItem(TAXONOMY_KEY, String(id));
    this.emit();
  }

  get current(): TaxonomyPublic | null {
    return this.list.find((t) => t.id === this.currentId) ?? null;
  }

  byId(id: number): TaxonomyPublic | null {
    return this.list.find((t) => t.id === id) ?? null;
  }

  async refresh(): Promise<TaxonomyPublic[]> {
    this.list = this.only === null ? await this.api.taxonomies() : [await this.api.taxonomy(this.only)];
    this.emit();
    return this.list;
  }

  async create(name: string): Promise<TaxonomyPublic> {
    const t = await this.api.createTaxonomy(name);
    await this.refresh();
    this.currentId = t.id;
    return t;
  }

  /** Labels of a taxonomy as last fetched (new labels appear after refresh). */
  labels(id: number): string[] {
    return this.byId(id)?.labels ?? [];
  }

  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private emit(): void {
    this.listeners.forEach((fn) => fn());
  }
}

type Handler = (action: string) => void;

/** Screen shortcuts: one active binding at a time, paused while a dialog is open. */
export class KeyRegistry {
  private bindings: { shortcuts: Shortcut[]; handler: Handler }[] = [];

  constructor(target: Document = document) {
    target.addEventListener("keydown", (e) => this.dispatch(e));
  }

  bind(shortcuts: Shortcut[], handler: Handler): () => void {
    const b = { shortcuts, handler };
    this.bindings.push(b);
    return () => {
      this.bindings = this.bindings.filter((x) => x !== b);
    };
  }

  private dispatch(e: KeyboardEvent): void {
    if (modalOpen() || e.defaultPrevented) return;
    const target = e.target as HTMLElement | null;
    const top = this.bindings[this.bindings.length - 1];
    if (!top) return;
    // Enter on a focused button or link clicks it; leave that to the browser.
    const clickable = target && (target.tagName === "BUTTON" || target.tagName === "A");
    if (e.key === "Enter" && clickable && target.dataset.shortcutEnter !== "true") return;
    const action = matchShortcut(
      { key: e.key, ctrlKey: e.ctrlKey, metaKey: e.metaKey, altKey: e.altKey, targetTag: target?.tagName ?? "", targetEditable: target?.isContentEditable },
      top.shortcuts,
    );
    if (action) {
      e.preventDefault();
      top.handler(action);
    }
  }
}

export interface AppContext {
  api: Api;
  notify: Notifier;
  taxonomies: TaxonomyStore;
  keys: KeyRegistry;
  navigate: (path: string, replace?: boolean) => void;
  /** A participant's study view: session screens show no way to other screens or sessions. */
  embedded: boolean;
}

export interface ContextOptions {
  /** Only this taxonomy (a participant's own). */
  taxonomy?: number;
  embedded?: boolean;
}

export function createContext(navigate: AppContext["navigate"], api: Api = defaultApi, options: ContextOptions = {}): AppContext {
  return {
    api,
    notify: new Notifier(),
    taxonomies: new TaxonomyStore(api, options.taxonomy ?? null),
    keys: new KeyRegistry(),
    navigate,
    embedded: options.embedded ?? false,
  };
}

/** The on-screen list of a screen's shortcuts (one entry per hint). */
export function shortcutBar(shortcuts: readonly Shortcut[], extra: [string, string][] = []): HTMLElement {
  const items: [string, string][] = [];
  const seen = new Set<string>();
  for (const s of shortcuts) {
    // Digit ranges share one description; the first carries the "1-n" hint.
    if (seen.has(s.description)) continue;
    const hint = s.hint ?? (s.keys[0].length === 1 ? s.keys[0].toUpperCase() : s.keys[0]);
    seen.add(s.description);
    items.push([hint, s.description]);
  }
  items.push(...extra);
  return h(
    "div",
    { class: "shortcuts", "aria-label": "Keyboard shortcuts" },
    items.map(([k, d]) => h("span", { class: "shortcut" }, kbd(k), " ", d)),
  );
}
