// Client-side routes: one path per screen, session screens with an optional session id.

export const SCREENS = [
  { view: "hil-ns", path: "/hil-ns", title: "HIL-NS" },
  { view: "swarm-chemistry", path: "/swarm-chemistry", title: "Swarm Chemistry" },
  { view: "hil-rand", path: "/hil-rand", title: "HIL-Rand" },
  { view: "automated", path: "/automated", title: "Automated" },
  { view: "taxonomy", path: "/taxonomy", title: "Taxonomy" },
  { view: "gallery", path: "/gallery", title: "Gallery" },
  { view: "playground", path: "/playground", title: "Playground" },
] as const;

export type ViewName = (typeof SCREENS)[number]["view"];
export type SessionMode = "hil-ns" | "swarm-chemistry" | "hil-rand" | "automated";
export const SESSION_MODES: readonly SessionMode[] = ["hil-ns", "swarm-chemistry", "hil-rand", "automated"];

export interface Route {
  view: ViewName | "not-found";
  /** A session id (session screens) or a taxonomy id (Taxonomy screen). */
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
    if (!/^\d+$/.test(parts[1]) || !(isSessionMode(screen.view) || screen.view === "taxonomy")) {
      return { view: "not-found", id: null, query, path: clean };
    }
    id = Number(parts[1]);
  }
  return { view: screen.view, id, query, path: clean };
}

export function isSessionMode(view: string): view is SessionMode {
  return (SESSION_MODES as readonly string[]).includes(view);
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
