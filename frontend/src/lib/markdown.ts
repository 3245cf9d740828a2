// A small, safe Markdown reader for study instructions: headings, paragraphs, lists, code,
// rules; **strong**, *emphasis*, `code` and [links](https://...). It returns a tree, never
// HTML: the screen builds DOM nodes from it, so no text a researcher writes is run as markup,
// and links go only to http(s) and mailto addresses.

export type Inline =
  | { kind: "text"; text: string }
  | { kind: "strong"; children: Inline[] }
  | { kind: "em"; children: Inline[] }
  | { kind: "code"; text: string }
  | { kind: "link"; href: string; children: Inline[] };

export type Block =
  | { kind: "heading"; level: number; children: Inline[] }
  | { kind: "paragraph"; children: Inline[] }
  | { kind: "list"; ordered: boolean; items: Inline[][] }
  | { kind: "code"; text: string }
  | { kind: "rule" };

/** The link target if it is safe to follow (http, https, mailto, or a path of this site). */
export function safeHref(href: string): string | null {
  const h = href.trim();
  if (/^(https?:|mailto:)/i.test(h)) return h;
  if (/^[/#?]/.test(h) && !h.startsWith("//")) return h;
  return null;
}

const PATTERNS: { kind: "code" | "strong" | "em" | "link"; re: RegExp }[] = [
  { kind: "code", re: /`([^`]+)`/ },
  { kind: "strong", re: /\*\*(.+?)\*\*|__(.+?)__/ },
  { kind: "em", re: /\*([^*\s][^*]*?)\*|_([^_\s][^_]*?)_/ },
  { kind: "link", re: /\[([^\]]+)\]\(([^)\s]+)\)/ },
];

function pushText(out: Inline[], text: string): void {
  if (!text) return;
  const last = out[out.length - 1];
  if (last && last.kind === "text") last.text += text;
  else out.push({ kind: "text", text });
}

/** Inline markup of one block's text. */
export function parseInline(text: string): Inline[] {
  const out: Inline[] = [];
  let rest = text;
  while (rest) {
    let best: { kind: (typeof PATTERNS)[number]["kind"]; m: RegExpExecArray } | null = null;
    for (const p of PATTERNS) {
      const m = p.re.exec(rest);
      if (m && (best === null || m.index < best.m.index)) best = { kind: p.kind, m };
    }
    const escape = rest.search(/\\[\\`*_[\]()#+\-.!]/);
    if (escape >= 0 && (best === null || escape < best.m.index)) {
      pushText(out, rest.slice(0, escape) + rest[escape + 1]);
      rest = rest.slice(escape + 2);
      continue;
    }
    if (best === null) {
      pushText(out, rest);
      break;
    }
    const { kind, m } = best;
    pushText(out, rest.slice(0, m.index));
    if (kind === "code") out.push({ kind: "code", text: m[1] });
    else if (kind === "link") {
      const href = safeHref(m[2]);
      if (href) out.push({ kind: "link", href, children: parseInline(m[1]) });
      else pushText(out, m[1]);
    } else out.push({ kind, children: parseInline(m[1] ?? m[2]) });
    rest = rest.slice(m.index + m[0].length);
  }
  return out;
}

const LIST_ITEM = /^\s{0,3}([-*+]|\d+[.)])\s+(.*)$/;

/** The blocks of a Markdown text. */
export function parseMarkdown(source: string): Block[] {
  const lines = source.replace(/\r\n?/g, "\n").split("\n");
  const blocks: Block[] = [];
  let para: string[] = [];
  const flush = (): void => {
    if (para.length) blocks.push({ kind: "paragraph", children: parseInline(para.join(" ")) });
    para = [];
  };
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    if (/^\s*```/.test(line)) {
      flush();
      const code: string[] = [];
      for (i++; i < lines.length && !/^\s*```/.test(lines[i]); i++) code.push(lines[i]);
      blocks.push({ kind: "code", text: code.join("\n") });
      continue;
    }
    const heading = /^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$/.exec(line);
    if (heading) {
      flush();
      blocks.push({ kind: "heading", level: heading[1].length, children: parseInline(heading[2]) });
      continue;
    }
    if (/^\s{0,3}([-*_])(\s*\1){2,}\s*$/.test(line)) {
      flush();
      blocks.push({ kind: "rule" });
      continue;
    }
    const item = LIST_ITEM.exec(line);
    if (item) {
      flush();
      const ordered = /\d/.test(item[1]);
      const items: Inline[][] = [];
      let j = i;
      for (; j < lines.length; j++) {
        const next = LIST_ITEM.exec(lines[j]);
        if (next && /\d/.test(next[1]) === ordered) items.push(parseInline(next[2]));
        else if (lines[j].trim() && /^\s+/.test(lines[j]) && items.length) {
          items[items.length - 1].push({ kind: "text", text: " " }, ...parseInline(lines[j].trim()));
        } else break;
      }
      blocks.push({ kind: "list", ordered, items });
      i = j - 1;
      continue;
    }
    if (!line.trim()) flush();
    else para.push(line.trim());
  }
  flush();
  return blocks;
}
