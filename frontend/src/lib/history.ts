// The Swarm Chemistry history: a tree of generations (Back then Advance branches).
//
// Node ids are the server's generation ids. The client records every transition it sees;
// the tree is kept per session in localStorage so a reload still shows it.

export type Origin = "initial" | "advance" | "skip" | "unknown";

export interface HistoryNode {
  id: number;
  parent: number | null;
  origin: Origin;
  /** Tiles of the parent bred from (0-based), for "advance". */
  selected: number[];
}

export interface HistoryRow {
  node: HistoryNode;
  /** Generation number: 0 for the root, parent's + 1. */
  depth: number;
  /** True for the node currently shown and its ancestors. */
  onPath: boolean;
  current: boolean;
}

export class HistoryTree {
  readonly nodes = new Map<number, HistoryNode>();

  constructor(nodes: Iterable<HistoryNode> = []) {
    for (const n of nodes) this.nodes.set(n.id, { ...n, selected: [...n.selected] });
  }

  /** Make sure a node exists (a node first seen with unknown parentage becomes a root). */
  ensure(id: number): HistoryNode {
    let node = this.nodes.get(id);
    if (!node) {
      node = { id, parent: null, origin: id === 0 ? "initial" : "unknown", selected: [] };
      this.nodes.set(id, node);
    }
    return node;
  }

  /** Record that ``child`` was made from ``parent`` by advance (with selection) or skip. */
  addChild(parent: number, child: number, origin: "advance" | "skip", selected: number[] = []): void {
    this.ensure(parent);
    if (child === parent) return;
    const existing = this.nodes.get(child);
    if (existing && existing.origin !== "unknown") return;
    this.nodes.set(child, { id: child, parent, origin, selected: [...selected] });
  }

  /** Record a Back from ``from`` that landed on ``to``: ``to`` is the parent of ``from``. */
  recordBack(from: number, to: number): void {
    const node = this.ensure(from);
    this.ensure(to);
    if (node.parent === null && from !== to && !this.isAncestor(from, to)) node.parent = to;
  }

  /** ``ancestor`` is ``id`` itself or one of its ancestors. */
  isAncestor(ancestor: number, id: number): boolean {
    let cur: number | null = id;
    const seen = new Set<number>();
    while (cur !== null && !seen.has(cur)) {
      if (cur === ancestor) return true;
      seen.add(cur);
      cur = this.nodes.get(cur)?.parent ?? null;
    }
    return false;
  }

  depth(id: number): number {
    let d = 0;
    let cur = this.nodes.get(id)?.parent ?? null;
    const seen = new Set<number>([id]);
    while (cur !== null && !seen.has(cur)) {
      seen.add(cur);
      d += 1;
      cur = this.nodes.get(cur)?.parent ?? null;
    }
    return d;
  }

  /** True when the lineage of ``id`` is known back to the first generation (depth is exact). */
  rooted(id: number): boolean {
    let cur: HistoryNode | undefined = this.nodes.get(id);
    const seen = new Set<number>();
    while (cur && cur.parent !== null && !seen.has(cur.id)) {
      seen.add(cur.id);
      cur = this.nodes.get(cur.parent);
    }
    return cur?.origin === "initial";
  }

  /** "Generation 3", or "Generation ? (id 7)" when this browser never saw how it was reached. */
  label(id: number): string {
    return this.rooted(id) ? `Generation ${this.depth(id) + 1}` : `Generation ? (id ${id})`;
  }

  /** How many Backs take ``from`` to ``to``, or null when ``to`` is not an ancestor. */
  backsTo(from: number, to: number): number | null {
    if (!this.isAncestor(to, from)) return null;
    return this.depth(from) - this.depth(to);
  }

  children(id: number | null): HistoryNode[] {
    return [...this.nodes.values()].filter((n) => n.parent === id).sort((a, b) => a.id - b.id);
  }

  /** Depth-first rows for display (roots in id order, children under their parent). */
  rows(current: number): HistoryRow[] {
    const out: HistoryRow[] = [];
    const visit = (node: HistoryNode, depth: number): void => {
      out.push({ node, depth, onPath: this.isAncestor(node.id, current), current: node.id === current });
      for (const c of this.children(node.id)) visit(c, depth + 1);
    };
    for (const root of this.children(null)) visit(root, 0);
    return out;
  }

  toJSON(): HistoryNode[] {
    return [...this.nodes.values()].sort((a, b) => a.id - b.id);
  }

  static fromJSON(data: unknown): HistoryTree {
    if (!Array.isArray(data)) return new HistoryTree();
    const nodes: HistoryNode[] = [];
    for (const raw of data) {
      if (typeof raw !== "object" || raw === null) continue;
      const r = raw as Record<string, unknown>;
      if (typeof r.id !== "number") continue;
      nodes.push({
        id: r.id,
        parent: typeof r.parent === "number" ? r.parent : null,
        origin: (["initial", "advance", "skip", "unknown"] as const).find((o) => o === r.origin) ?? "unknown",
        selected: Array.isArray(r.selected) ? r.selected.filter((s): s is number => typeof s === "number") : [],
      });
    }
    return new HistoryTree(nodes);
  }
}

/** A one-line description of how a node was made, for the history list. */
export function describeNode(node: HistoryNode): string {
  switch (node.origin) {
    case "initial":
      return "first generation";
    case "advance":
      return node.selected.length === 2
        ? `bred from swarms ${node.selected[0] + 1} + ${node.selected[1] + 1}`
        : `mutated from swarm ${(node.selected[0] ?? 0) + 1}`;
    case "skip":
      return "8 new random swarms";
    default:
      return "earlier generation";
  }
}
