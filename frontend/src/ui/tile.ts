// Animated GIF tiles: an <img> that says so when its render fails, with a retry.

import { h } from "./dom";

export function gifImage(url: string, alt: string, size = 300): HTMLImageElement {
  const img = h("img", { class: "gif", src: url, alt, width: size, height: size, decoding: "async" });
  let retried = false;
  img.addEventListener("error", () => {
    img.classList.add("failed");
    if (!retried) {
      retried = true; // one retry: the render may have been in flight when the request timed out
      window.setTimeout(() => {
        img.src = `${url}${url.includes("?") ? "&" : "?"}retry=1`;
      }, 1000);
    }
  });
  img.addEventListener("load", () => img.classList.remove("failed"));
  return img;
}

/** A placeholder with the same footprint as a GIF while a generation is computed. */
export function placeholder(text: string): HTMLElement {
  return h("div", { class: "gif placeholder" }, h("span", { class: "spinner", "aria-hidden": "true" }), h("span", {}, text));
}
