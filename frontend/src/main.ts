// Bootstrap: who is this (GET /api/auth)? A participant gets their study view only; without a
// needed token, the login page; otherwise the app: the navigation bar, the current taxonomy,
// client-side routing between screens.

import "./styles.css";
import { html, nothing, render, type TemplateResult } from "lit-html";
import { api, type AuthPublic } from "./api/client";
import { parseRoute, routePath, SCREENS, type Route } from "./lib/router";
import { createContext, type AppContext, type View } from "./ui/context";
import { h, replace } from "./ui/dom";
import { automatedView } from "./views/automated";
import { chemistryView } from "./views/chemistry";
import { galleryView } from "./views/gallery";
import { guidedView } from "./views/guided";
import { hilNsView } from "./views/hilns";
import { hilRandView } from "./views/hilrand";
import { joinFailedPage, joinWithLink, loginPage } from "./views/login";
import { playgroundView } from "./views/playground";
import { studiesView } from "./views/studies";
import { StudyScreen } from "./views/study";
import { taxonomyView } from "./views/taxonomy";

// What older builds kept client-side (seen tiles, the Chemistry tree) now comes from the server.
for (const key of Object.keys(localStorage)) {
  if (/^swarmatlas\.(hil-ns|automated)\.\d+\.seen$|^swarmatlas\.chemistry\.\d+\.tree$/.test(key)) localStorage.removeItem(key);
}

/** A handle for the end-to-end tests and the browser console. */
function expose(ctx: AppContext, currentView: () => View | null): void {
  (window as unknown as { swarmatlas: unknown }).swarmatlas = { ctx, currentView };
}

function notFound(route: Route): HTMLElement {
  const el = h("div", { class: "screen panel" });
  render(html`<h1>Not found</h1><p>There is no screen at ${route.path}. <a href=${routePath("gallery")}>Go to the gallery</a>.</p>`, el);
  return el;
}

function mount(ctx: AppContext, route: Route): View {
  switch (route.view) {
    case "hil-ns":
      return hilNsView(ctx, route);
    case "swarm-chemistry":
      return chemistryView(ctx, route);
    case "hil-rand":
      return hilRandView(ctx, route);
    case "automated":
      return automatedView(ctx, route);
    case "guided":
      return guidedView(ctx, route);
    case "taxonomy":
      return taxonomyView(ctx, route);
    case "gallery":
      return galleryView(ctx);
    case "playground":
      return playgroundView(ctx, route.query);
    case "studies":
      return studiesView(ctx, route);
    default:
      return { el: notFound(route) };
  }
}

/** What the app's top bar shows. */
interface ShellState {
  view: Route["view"];
  taxonomy: string;
  health: { state: "" | "ok" | "down"; title: string };
}

function topBar(st: ShellState, who: AuthPublic | null): TemplateResult {
  const logout = () => void api.logout().finally(() => location.assign("/"));
  return html`<a class="brand" href="/" aria-label="SwarmAtlas home"><span class="brand-mark" aria-hidden="true"></span>SwarmAtlas</a>
    <nav aria-label="Screens">${SCREENS.map((s) => html`<a href=${s.path} class="nav-link" data-view=${s.view} aria-current=${s.view === st.view ? "page" : nothing}>${s.title}</a>`)}</nav>
    <span class="spacer"></span>
    <a class="nav-taxonomy" href="/taxonomy" title="The taxonomy discoveries are saved into">${st.taxonomy}</a>
    ${who?.role === "admin" ? html`<button type="button" class="subtle logout" @click=${logout}>Log out</button>` : nothing}
    <span class="health${st.health.state ? ` ${st.health.state}` : ""}" title=${st.health.title}></span>`;
}

/** The app of the researcher (or of the single user). */
async function appShell(root: HTMLElement, who: AuthPublic | null): Promise<void> {
  const ctx = createContext((path, replaceState = false) => {
    if (replaceState) history.replaceState(null, "", path);
    else history.pushState(null, "", path);
    show();
  });
  const main = h("main", { id: "main", class: "main" });
  const header = h("header", { class: "topbar" });
  let bar: ShellState = { view: "not-found", taxonomy: "", health: { state: "", title: "server" } };
  const drawBar = (patch: Partial<ShellState>): void => {
    bar = { ...bar, ...patch };
    render(topBar(bar, who), header);
  };
  let view: View | null = null;
  const show = (): void => {
    const route = parseRoute(location.pathname, location.search);
    view?.destroy?.();
    view = mount(ctx, route);
    replace(main, view.el);
    drawBar({ view: route.view });
    const title = SCREENS.find((s) => s.view === route.view)?.title ?? "Not found";
    document.title = `${title} · SwarmAtlas`;
    main.focus({ preventScroll: true });
    window.scrollTo(0, 0);
  };
  const renderTaxonomy = (): void => {
    const t = ctx.taxonomies.current;
    drawBar({ taxonomy: t ? `Taxonomy: ${t.name} (${t.discovery_count})` : "No taxonomy" });
  };
  // Same-origin links navigate without a page load.
  document.addEventListener("click", (e) => {
    const a = (e.target as HTMLElement).closest("a");
    if (!a || e.defaultPrevented || e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey || a.hasAttribute("download") || a.target) return;
    const url = new URL(a.href, location.href);
    if (url.origin !== location.origin || url.pathname.startsWith("/api") || url.pathname.startsWith("/docs")) return;
    e.preventDefault();
    ctx.navigate(url.pathname + url.search);
  });
  window.addEventListener("popstate", show);
  main.tabIndex = -1;
  drawBar({});
  replace(root, header, main);
  document.body.append(ctx.notify.el);
  ctx.taxonomies.onChange(renderTaxonomy);
  expose(ctx, () => view);
  try {
    await ctx.taxonomies.refresh();
    const hl = await ctx.api.health();
    drawBar({ health: { state: "ok", title: `server ${hl.version}, ${hl.workers} workers` } });
  } catch (e) {
    drawBar({ health: { state: "down", title: "server" } });
    ctx.notify.error(e, "The server is not answering");
  }
  show();
}

/** A participant's study, and nothing else. */
async function participantShell(root: HTMLElement): Promise<void> {
  if (location.pathname !== "/study") history.replaceState(null, "", "/study");
  const me = await api.me();
  const ctx = createContext(() => undefined, api, { taxonomy: me.taxonomy_id, embedded: true });
  await ctx.taxonomies.refresh().catch((e: unknown) => ctx.notify.error(e, "Loading your labels"));
  const header = h("header", { class: "topbar" }, h("span", { class: "brand" }, h("span", { class: "brand-mark", "aria-hidden": "true" }), "SwarmAtlas"), h("span", { class: "spacer" }), h("span", { class: "nav-taxonomy" }, me.study_name));
  const screen = new StudyScreen(ctx);
  const main = h("main", { id: "main", class: "main" }, screen.el);
  replace(root, header, main);
  document.body.append(ctx.notify.el);
  document.title = `${me.study_name} · SwarmAtlas`;
  expose(ctx, () => screen);
}

async function boot(): Promise<void> {
  const root = document.querySelector<HTMLDivElement>("#app")!;
  if (location.pathname.startsWith("/join/")) {
    const failed = await joinWithLink(api, location.hash);
    if (failed) {
      replace(root, joinFailedPage(failed));
      return;
    }
  }
  let who: AuthPublic | null = null;
  try {
    who = await api.auth();
  } catch {
    who = null; // the server is down: the app says so
  }
  if (who?.role === "participant") {
    return participantShell(root).catch((e: unknown) => {
      replace(root, joinFailedPage(e instanceof Error ? e.message : String(e)));
    });
  }
  if (who?.role === "anonymous") {
    replace(root, loginPage(api, who.detail ?? null, () => location.reload()));
    document.title = "Log in · SwarmAtlas";
    return;
  }
  return appShell(root, who);
}

void boot();
