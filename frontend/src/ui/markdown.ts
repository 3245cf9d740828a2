// Study instructions on screen: the Markdown tree of lib/markdown.ts as DOM nodes (text nodes
// only: nothing a researcher writes becomes markup).

import { parseMarkdown, type Block, type Inline } from "../lib/markdown";
import { h } from "./dom";

function inline(node: Inline): Node {
  switch (node.kind) {
    case "text":
      return document.createTextNode(node.text);
    case "code":
      return h("code", {}, node.text);
    case "strong":
      return h("strong", {}, node.children.map(inline));
    case "em":
      return h("em", {}, node.children.map(inline));
    case "link":
      return h("a", { href: node.href, target: "_blank", rel: "noopener noreferrer" }, node.children.map(inline));
  }
}

function block(node: Block): HTMLElement {
  switch (node.kind) {
    case "heading": {
      const level = Math.min(6, node.level + 1); // the screen's own title is the h2
      return h(`h${level}` as "h3", {}, node.children.map(inline));
    }
    case "paragraph":
      return h("p", {}, node.children.map(inline));
    case "list":
      return h(node.ordered ? "ol" : "ul", {}, node.items.map((item) => h("li", {}, item.map(inline))));
    case "code":
      return h("pre", {}, h("code", {}, node.text));
    case "rule":
      return h("hr", {});
  }
}

/** The rendered Markdown of ``source`` in a ``.markdown`` container. */
export function markdown(source: string): HTMLElement {
  return h("div", { class: "markdown" }, parseMarkdown(source).map(block));
}
