// Animated GIF tiles: an <img> that says so when its render fails, with a retry.

import { html, type TemplateResult } from "lit-html";

function retryOnce(e: Event): void {
  const img = e.currentTarget as HTMLImageElement;
  img.classList.add("failed");
  const url = img.getAttribute("src") ?? "";
  if (url.includes("retry=1")) return;
  // one retry: the render may have been in flight when the request timed out
  window.setTimeout(() => {
    img.src = `${url}${url.includes("?") ? "&" : "?"}retry=1`;
  }, 1000);
}

function loaded(e: Event): void {
  (e.currentTarget as HTMLImageElement).classList.remove("failed");
}

/** An animated GIF that says so when its render fails, and retries it once. */
export function gif(url: string, alt: string, size = 300, lazy = false): TemplateResult {
  return html`<img class="gif" src=${url} alt=${alt} width=${size} height=${size} decoding="async" loading=${lazy ? "lazy" : "eager"} @error=${retryOnce} @load=${loaded} />`;
}

/** A placeholder with the same footprint as a GIF while a generation is computed. */
export function waiting(text: string): TemplateResult {
  return html`<div class="gif placeholder"><span class="spinner" aria-hidden="true"></span><span>${text}</span></div>`;
}

/** A <kbd> hint next to a control. */
export function key(text: string): TemplateResult {
  return html`<kbd>${text}</kbd>`;
}
