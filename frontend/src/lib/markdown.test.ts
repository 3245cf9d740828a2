import { describe, expect, it } from "vitest";
import { parseInline, parseMarkdown, safeHref } from "./markdown";

describe("parseMarkdown", () => {
  it("reads headings, paragraphs, lists, code and rules", () => {
    const blocks = parseMarkdown("# Welcome\n\nFind swarms\nthat move.\n\n- one\n- two\n  more\n\n1. first\n2. second\n\n---\n```\n<b>raw</b>\n```");
    expect(blocks.map((b) => b.kind)).toEqual(["heading", "paragraph", "list", "list", "rule", "code"]);
    expect(blocks[0]).toEqual({ kind: "heading", level: 1, children: [{ kind: "text", text: "Welcome" }] });
    expect(blocks[1]).toEqual({ kind: "paragraph", children: [{ kind: "text", text: "Find swarms that move." }] });
    expect(blocks[2]).toMatchObject({ kind: "list", ordered: false, items: [[{ text: "one" }], [{ text: "two" }, { text: " " }, { text: "more" }]] });
    expect(blocks[3]).toMatchObject({ kind: "list", ordered: true });
    expect(blocks[5]).toEqual({ kind: "code", text: "<b>raw</b>" });
  });

  it("keeps markup as text, never as HTML", () => {
    const [p] = parseMarkdown("<script>alert(1)</script> & <b>x</b>");
    expect(p).toEqual({ kind: "paragraph", children: [{ kind: "text", text: "<script>alert(1)</script> & <b>x</b>" }] });
  });
});

describe("parseInline", () => {
  it("reads strong, emphasis, code and links, nested", () => {
    expect(parseInline("a **bold *and* more** `x*y` [site](https://example.org) _e_")).toEqual([
      { kind: "text", text: "a " },
      { kind: "strong", children: [{ kind: "text", text: "bold " }, { kind: "em", children: [{ kind: "text", text: "and" }] }, { kind: "text", text: " more" }] },
      { kind: "text", text: " " },
      { kind: "code", text: "x*y" },
      { kind: "text", text: " " },
      { kind: "link", href: "https://example.org", children: [{ kind: "text", text: "site" }] },
      { kind: "text", text: " " },
      { kind: "em", children: [{ kind: "text", text: "e" }] },
    ]);
  });

  it("drops links that could run code, keeping their text", () => {
    expect(parseInline("[click](javascript:alert(1))")).toEqual([{ kind: "text", text: "click)" }]);
    expect(parseInline("[x](data:text/html,hi)")).toEqual([{ kind: "text", text: "x" }]);
    expect(parseInline("\\*not emphasis\\*")).toEqual([{ kind: "text", text: "*not emphasis*" }]);
  });
});

describe("safeHref", () => {
  it("allows http(s), mailto and this site's paths only", () => {
    expect(safeHref("https://a.example/x")).toBe("https://a.example/x");
    expect(safeHref("mailto:me@a.example")).toBe("mailto:me@a.example");
    expect(safeHref("/study")).toBe("/study");
    for (const bad of ["javascript:alert(1)", "JAVASCRIPT:x", "data:text/html,x", "//evil.example", "vbscript:x"]) expect(safeHref(bad)).toBeNull();
  });
});
