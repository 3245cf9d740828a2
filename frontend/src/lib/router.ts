// Client-side routes: one path per screen, session screens with an optional session id.

import type { Mode } from "../api/client";

/** The discovery modes: the backend's Mode (from the OpenAPI schema). */
export type SessionMode = Mode;

/** One screen per mode: a Record over Mode, so a mode the backend adds or drops is a build error. */
const MODE_TITLES: Record<SessionMode, string> = {
  "hil-ns": "HIL-NS",
  "swarm-chemistry": "Swarm Chemistry",
  "hil-rand": "HIL-Rand",
  automated: "Automated",
  guided: "Guided",
};
const OTHER_SCREENS = [
  { view: "taxonomy", title: "Taxonomy" },
  { view: "gallery", title: "Gallery" },
  { view: "playground", title: "Playground" },
  { view: "studies", title: "Studies" },
] as const;

export type ViewName = SessionMode | (typeof OTHER_SCREENS)[number]["view"];
export const SESSION_MODES: readonly SessionMode[] = Object.keys(MODE_TITLES).filter(isSessionModeKey);
export const SCREENS: readonly { view: ViewName; path: string; title: string }[] = [
  ...SESSION_MODES.map((m) => ({ view: m, path: `/${m}`, title: MODE_TITLES[m] })),
  ...OTHER_SCREENS.map((o) => ({ view: o.view, path: `/${o.view}`, title: o.title })),
];

function isSessionModeKey(key: string): key is SessionMode {
  return key in MODE_TITLES;
}

export interface Route {
  view: ViewName | "not-found";
  /** A session id (session screens), a taxonomy id (Taxonomy) or a study id (Studies). */
  id: number | null;
  query: Record<string, string>;
  path: string;
}

export const DEFAULT_PATH = "/hil-ns";

/** Parse a location's pathname and search string into a route (unknown paths: "not-found"). */
export function parseRoute(pathname: string, search = ""): Route {
  const query: Record<string, string> = {};
  new URLSearchParams(search).forEach((v, k) => {
    query[k] = v;
  });
  const clean = pathname.replace(/\/+$/, "") || "/";
  if (clean === "/") return { view: "hil-ns", id: null, query, path: DEFAULT_PATH };
  const parts = clean.split("/").filter(Boolean);
  const screen = SCREENS.find((s) => s.path === `/${parts[0]}`);
  if (!screen || parts.length > 2) return { view: "not-found", id: null, query, path: clean };
  let id: number | null = null;
  if (parts.length === 2) {
    if (!/^\d+$/.test(parts[1]) || !(isSessionMode(screen.view) || screen.view === "taxonomy" || screen.view === "studies")) {
      return { view: "not-found", id: null, query, path: clean };
    }
    id = Number(parts[1]);
  }
  return { view: screen.view, id, query, path: clean };
}

export function isSessionMode(view: string): view is SessionMode {
  return isSessionModeKey(view);
}

/** The path of a screen, with an id and query when given. */
export function routePath(view: ViewName, id?: number | null, query?: Record<string, string>): string {
  const screen = SCREENS.find((s) => s.view === view)!;
  let path = id === undefined || id === null ? screen.path : `${screen.path}/${id}`;
  const qs = query ? new URLSearchParams(query).toString() : "";
  if (qs) path += `?${qs}`;
  return path;
}

export function screenTitle(view: ViewName | SessionMode): string {
  return SCREENS.find((s) => s.view === view)?.title ?? view;
}
