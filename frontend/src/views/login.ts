// The login page (a server with an admin token): the token is sent once and kept by the
// browser in an HttpOnly, SameSite=Strict cookie, which no script and no other site can read.
// Participants do not log in here: their link does it for them (views/join.ts).

import { html, render, type TemplateResult } from "lit-html";
import type { Api } from "../api/client";
import { h } from "../ui/dom";

interface LoginState {
  message: string;
  sending: boolean;
}

function loginTemplate(st: LoginState, submit: (e: SubmitEvent) => void): TemplateResult {
  return html`<form class="panel login" aria-label="Log in" @submit=${submit}>
    <h1>SwarmAtlas: log in</h1>
    <p class="intro">This server asks for a token. Researchers: enter the admin token (SWARMATLAS_ADMIN_TOKEN, or the file given to serve --admin-token-file). Participants: open the link you were given instead.</p>
    <div class="field wide"><label class="field-label" for="admin-token">Admin token</label><input type="password" id="admin-token" name="token" autocomplete="current-password" required aria-label="Admin token" /></div>
    <p class="field-error" role="alert">${st.message}</p>
    <div class="actions"><button type="submit" class="primary" ?disabled=${st.sending}>Log in</button></div>
  </form>`;
}

export function loginPage(api: Api, detail: string | null, onDone: () => void): HTMLElement {
  const el = h("main", { class: "main narrow" });
  let state: LoginState = { message: detail && !detail.startsWith("this server needs a token") ? detail : "", sending: false };
  const update = (patch: Partial<LoginState>): void => {
    state = { ...state, ...patch };
    render(loginTemplate(state, submit), el);
  };
  const submit = (e: SubmitEvent): void => {
    e.preventDefault();
    const input = el.querySelector<HTMLInputElement>("#admin-token")!;
    update({ sending: true });
    api
      .login(input.value.trim())
      .then(() => onDone())
      .catch((err: unknown) => {
        update({ message: err instanceof Error ? err.message : String(err), sending: false });
        input.select();
      });
  };
  update({});
  return el;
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
