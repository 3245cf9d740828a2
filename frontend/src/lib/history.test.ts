import { describe, expect, it } from "vitest";
import { describeNode, HistoryTree, type TreeNode } from "./history";

function node(id: number, parent_id: number | null, origin: TreeNode["origin"], selected: number[], depth: number): TreeNode {
  return { id, parent_id, origin, selected, depth, generation_number: depth + 1 };
}

// What GET /tree answers after: 0 -advance-> 1 -skip-> 2; Back to 1; 1 -advance-> 3.
const SERVER: TreeNode[] = [node(0, null, "initial", [], 0), node(1, 0, "advance", [1, 4], 1), node(2, 1, "skip", [], 2), node(3, 1, "advance", [0], 2)];

describe("HistoryTree", () => {
  it("lists the server's tree depth-first with the shown path marked", () => {
    const rows = new HistoryTree(SERVER).rows(3);
    expect(rows.map((r) => [r.node.id, r.depth, r.onPath, r.current])).toEqual([
      [0, 0, true, false],
      [1, 1, true, false],
      [2, 2, false, false],
      [3, 2, true, true],
    ]);
  });
  it("orders children under their parent whatever order the nodes arrive in", () => {
    const rows = new HistoryTree([...SERVER].reverse()).rows(2);
    expect(rows.map((r) => r.node.id)).toEqual([0, 1, 2, 3]);
    expect(rows.filter((r) => r.onPath).map((r) => r.node.id)).toEqual([0, 1, 2]);
  });
  it("labels by generation number, never by node id", () => {
    const t = new HistoryTree(SERVER);
    expect(t.label(3)).toBe("Generation 3");
    expect(t.label(2)).toBe("Generation 3");
    expect(t.label(1)).toBe("Generation 2");
    expect(t.label(9)).toBe("Generation …");
    expect(new HistoryTree().rows(null)).toEqual([]);
  });
  it("does not loop on a malformed tree", () => {
    const t = new HistoryTree([node(0, 1, "advance", [0], 1), node(1, 0, "advance", [0], 1)]);
    expect(t.isAncestor(5, 0)).toBe(false);
    expect(t.rows(0)).toEqual([]); // no root: nothing to show rather than a hang
  });
  it("describes how each generation was made", () => {
    const t = new HistoryTree(SERVER);
    expect(describeNode(t.nodes.get(1)!)).toBe("bred from swarms 2 + 5");
    expect(describeNode(t.nodes.get(3)!)).toBe("mutated from swarm 1");
    expect(describeNode(t.nodes.get(2)!)).toBe("8 new random swarms");
    expect(describeNode(t.nodes.get(0)!)).toBe("first generation");
  });
});
