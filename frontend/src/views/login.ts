// The login page (a server with an admin token): the token is sent once and kept by the
// browser in an HttpOnly, SameSite=Strict cookie, which no script and no other site can read.
// Participants do not log in here: their link does it for them (views/join.ts).

import type { Api } from "../api/client";
import { h } from "../ui/dom";

export function loginPage(api: Api, detail: string | null, onDone: () => void): HTMLElement {
  const input = h("input", { type: "password", id: "admin-token", name: "token", autocomplete: "current-password", required: true, "aria-label": "Admin token" });
  const message = h("p", { class: "field-error", role: "alert" }, detail && !detail.startsWith("this server needs a token") ? detail : "");
  const submit = h("button", { type: "submit", class: "primary" }, "Log in");
  const form = h(
    "form",
    { class: "panel login", "aria-label": "Log in" },
    h("h1", {}, "SwarmAtlas: log in"),
    h("p", { class: "intro" }, "This server asks for a token. Researchers: enter the admin token (SWARMATLAS_ADMIN_TOKEN, or the file given to serve --admin-token-file). Participants: open the link you were given instead."),
    h("div", { class: "field wide" }, h("label", { class: "field-label", for: "admin-token" }, "Admin token"), input),
    message,
    h("div", { class: "actions" }, submit),
  );
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    submit.disabled = true;
    api
      .login(input.value.trim())
      .then(() => onDone())
      .catch((err: unknown) => {
        message.textContent = err instanceof Error ? err.message : String(err);
        submit.disabled = false;
        input.select();
      });
  });
  return h("main", { class: "main narrow" }, form);
}

/** A participant's link: ``/join/<code>#<token>``. Logs in with the token (the part after
 *  ``#``, which the browser never sends in a request) and drops it from the address bar. */
export async function joinWithLink(api: Api, hash: string): Promise<string | null> {
  const token = decodeURIComponent(hash.replace(/^#/, "")).trim();
  if (!token) return "This link is incomplete: the part after “#” is missing. Open the whole link you were given.";
  try {
    await api.login(token);
  } catch (e) {
    return e instanceof Error ? e.message : String(e);
  }
  history.replaceState(null, "", "/study");
  return null;
}

export function joinFailedPage(message: string): HTMLElement {
  return h("main", { class: "main narrow" }, h("section", { class: "panel", role: "alert" }, h("h1", {}, "This link does not open a study"), h("p", {}, message), h("p", { class: "muted" }, "Ask the researcher for a new link.")));
}
