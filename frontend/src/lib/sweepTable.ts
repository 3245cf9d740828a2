// Table I of the paper (automated discovery): the header groups, each cell's text and the
// session a cell links to. Pure functions over the API's SweepTablePublic.

export interface SweepColumnLike {
  key: string;
  family: string;
  family_title: string;
}

export interface SweepCellLike {
  row: string;
  column: string;
  mean: number | null;
  se: number | null;
  n: number;
  labelled: number;
  session_ids: number[];
  unlabelled_session_ids: number[];
}

export interface FamilyGroup {
  family: string;
  title: string;
  span: number;
}

export const EMPTY_CELL = "—";

/** Consecutive columns of one representation family, for the first header row. */
export function familyGroups(columns: readonly SweepColumnLike[]): FamilyGroup[] {
  const groups: FamilyGroup[] = [];
  for (const c of columns) {
    const last = groups[groups.length - 1];
    if (last && last.family === c.family) last.span += 1;
    else groups.push({ family: c.family, title: c.family_title, span: 1 });
  }
  return groups;
}

/** ``"7.67 ± 0.88"`` (the paper's two decimals); "—" when no session of the cell is labelled. */
export function cellValue(cell: SweepCellLike | undefined): string {
  if (!cell || cell.mean === null || cell.labelled === 0) return EMPTY_CELL;
  return `${cell.mean.toFixed(2)} ± ${(cell.se ?? 0).toFixed(2)}`;
}

/** ``"1/3 labelled"``; empty when the cell has no session at all. */
export function cellHint(cell: SweepCellLike | undefined): string {
  if (!cell || cell.n === 0) return "";
  return `${cell.labelled}/${cell.n} labelled`;
}

/** The session a cell's link opens: the first one still to label, else the first one. */
export function cellSession(cell: SweepCellLike | undefined): number | null {
  if (!cell) return null;
  return cell.unlabelled_session_ids[0] ?? cell.session_ids[0] ?? null;
}

/** Cells by ``row`` then ``column`` key. */
export function cellIndex<C extends SweepCellLike>(cells: readonly C[]): Map<string, Map<string, C>> {
  const out = new Map<string, Map<string, C>>();
  for (const c of cells) {
    if (!out.has(c.row)) out.set(c.row, new Map());
    out.get(c.row)!.set(c.column, c);
  }
  return out;
}

/** Whether any sweep session exists (the panel opens by itself then). */
export function hasSweep(cells: readonly SweepCellLike[]): boolean {
  return cells.some((c) => c.n > 0);
}
