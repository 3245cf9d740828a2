// The "Table I: automated discovery" panel of the Taxonomy screen: the paper's layout (two
// header rows, four rows), "mean ± se" per cell with "n/3 labelled" and a link to a session.

import type { SweepCellPublic, SweepTablePublic } from "../api/client";
import { routePath } from "../lib/router";
import { cellHint, cellIndex, cellSession, cellValue, familyGroups, hasSweep } from "../lib/sweepTable";
import { h } from "./dom";

const COMMAND = "swarmatlas experiment automated --out RESULTS --data-dir DATA";

function cellElement(cell: SweepCellPublic | undefined, rowTitle: string, colTitle: string, first: boolean): HTMLElement {
  const value = cellValue(cell);
  const hint = cellHint(cell);
  const session = cellSession(cell);
  const others = (cell?.session_ids ?? []).map((id) =>
    h("a", { href: routePath("automated", id), class: "sweep-session", title: `Automated session ${id}` }, `#${id}`));
  return h("td", { class: first ? "sweep-first" : undefined, "data-cell": cell ? `${cell.row}/${cell.column}` : undefined, "aria-label": `${rowTitle}, ${colTitle}: ${value}${hint ? `, ${hint}` : ""}` },
    session === null
      ? h("span", { class: "sweep-value muted" }, value)
      : h("a", { class: "sweep-link", href: routePath("automated", session), title: cell && cell.unlabelled ? `label Automated session ${session}` : `open Automated session ${session}` },
          h("span", { class: "sweep-value" }, value),
          h("span", { class: "sweep-hint muted small" }, hint)),
    others.length > 1 ? h("span", { class: "sweep-sessions small" }, others) : null);
}

/** The panel; open by itself when a sweep exists, with the command to run one otherwise. */
export function sweepTablePanel(table: SweepTablePublic): HTMLElement {
  const idx = cellIndex(table.cells);
  const groups = familyGroups(table.columns);
  const head = h("thead", {},
    h("tr", {}, h("th", { rowspan: 2, scope: "col" }, ""), groups.map((g) => h("th", { colspan: g.span, scope: "colgroup", class: "sweep-family" }, g.title))),
    h("tr", {}, table.columns.map((c, i) => h("th", { scope: "col", class: i === 0 || table.columns[i - 1].family !== c.family ? "sweep-first" : undefined }, c.method_title))));
  const body = h("tbody", {}, table.rows.map((r) =>
    h("tr", {}, h("th", { scope: "row" }, r.title),
      table.columns.map((c, i) => cellElement(idx.get(r.key)?.get(c.key), r.title, `${c.family_title} ${c.method_title}`, i === 0 || table.columns[i - 1].family !== c.family)))));
  const found = hasSweep(table.cells);
  const note = found
    ? h("p", { class: "muted small" }, `Distinct behaviours labelled per session, mean ± standard error over the seeds; labels are saved into “${table.taxonomy}”. A cell links to its sessions.`)
    : h("p", { class: "muted small" }, "No automated sweep in this data folder yet. Run ", h("code", {}, COMMAND), ", then restart the server with the same data folder.");
  const details = h("details", { class: "panel sweep", "data-testid": "sweep-table", open: found },
    h("summary", {}, h("h2", {}, "Table I: automated discovery")),
    h("div", { class: "sweep-scroll" }, h("table", { class: "sweep-table", "aria-label": "Table I: automated discovery" }, head, body)),
    note);
  return details;
}
