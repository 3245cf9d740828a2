// The Swarm Chemistry history: the server's tree of generations (GET /api/sessions/{id}/tree),
// laid out for the History panel. Back then Advance branches; every node can be shown again
// (POST /api/sessions/{id}/goto). Node ids count creations; people see generation numbers.

import type { TreeNode } from "../api/client";

export type { TreeNode };

export interface HistoryRow {
  node: TreeNode;
  /** Indentation: the node's depth in the tree. */
  depth: number;
  /** True for the node currently shown and its ancestors. */
  onPath: boolean;
  current: boolean;
}

export class HistoryTree {
  readonly nodes = new Map<number, TreeNode>();

  constructor(nodes: Iterable<TreeNode> = []) {
    for (const n of nodes) this.nodes.set(n.id, { ...n, selected: [...n.selected] });
  }

  get size(): number {
    return this.nodes.size;
  }

  /** ``ancestor`` is ``id`` itself or one of its ancestors. */
  isAncestor(ancestor: number, id: number): boolean {
    let cur: number | null = id;
    const seen = new Set<number>();
    while (cur !== null && !seen.has(cur)) {
      if (cur === ancestor) return true;
      seen.add(cur);
      cur = this.nodes.get(cur)?.parent_id ?? null;
    }
    return false;
  }

  children(id: number | null): TreeNode[] {
    return [...this.nodes.values()].filter((n) => n.parent_id === id).sort((a, b) => a.id - b.id);
  }

  /** Depth-first rows for display (roots in id order, children under their parent). */
  rows(current: number | null): HistoryRow[] {
    const out: HistoryRow[] = [];
    const visit = (node: TreeNode): void => {
      out.push({ node, depth: node.depth, onPath: current !== null && this.isAncestor(node.id, current), current: node.id === current });
      for (const c of this.children(node.id)) visit(c);
    };
    for (const root of this.children(null)) visit(root);
    return out;
  }

  /** "Generation 3" (the server's generation number; node ids are never shown). */
  label(id: number): string {
    const node = this.nodes.get(id);
    return node ? `Generation ${node.generation_number}` : "Generation …";
  }
}

/** A one-line description of how a node was made, for the history list. */
export function describeNode(node: TreeNode): string {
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
