import { describe, expect, it } from "vitest";
import { describeNode, HistoryTree } from "./history";

function branched(): HistoryTree {
  // 0 -advance-> 1 -skip-> 2; Back to 1; 1 -advance-> 3
  const t = new HistoryTree();
  t.ensure(0);
  t.addChild(0, 1, "advance", [1, 4]);
  t.addChild(1, 2, "skip");
  t.recordBack(2, 1);
  t.addChild(1, 3, "advance", [0]);
  return t;
}

describe("HistoryTree", () => {
  it("branches after Back then Advance and lists rows depth-first", () => {
    const rows = branched().rows(3);
    expect(rows.map((r) => [r.node.id, r.depth, r.onPath, r.current])).toEqual([
      [0, 0, true, false],
      [1, 1, true, false],
      [2, 2, false, false],
      [3, 2, true, true],
    ]);
  });
  it("counts the Backs to an ancestor and refuses other branches", () => {
    const t = branched();
    expect(t.backsTo(3, 0)).toBe(2);
    expect(t.backsTo(3, 1)).toBe(1);
    expect(t.backsTo(3, 3)).toBe(0);
    expect(t.backsTo(3, 2)).toBeNull();
  });
  it("learns a parent from a Back when the node was first seen without one", () => {
    const t = new HistoryTree();
    t.ensure(5);
    t.recordBack(5, 2);
    expect(t.nodes.get(5)!.parent).toBe(2);
    expect(t.depth(5)).toBe(1);
  });
  it("labels generations by depth only when their lineage is known", () => {
    const t = branched();
    expect(t.label(3)).toBe("Generation 3");
    t.ensure(9);
    expect(t.label(9)).toBe("Generation ? (id 9)");
  });
  it("never makes a cycle from a bogus Back", () => {
    const t = branched();
    t.recordBack(0, 3);
    expect(t.nodes.get(0)!.parent).toBeNull();
  });
  it("survives JSON and drops junk", () => {
    const t = HistoryTree.fromJSON(JSON.parse(JSON.stringify(branched().toJSON())));
    expect(t.rows(3).map((r) => r.node.id)).toEqual([0, 1, 2, 3]);
    expect(HistoryTree.fromJSON("nope").nodes.size).toBe(0);
    expect(HistoryTree.fromJSON([{ id: "x" }, null, { id: 4, origin: "weird" }]).nodes.get(4)!.origin).toBe("unknown");
  });
  it("describes how each generation was made", () => {
    const t = branched();
    expect(describeNode(t.nodes.get(1)!)).toBe("bred from swarms 2 + 5");
    expect(describeNode(t.nodes.get(3)!)).toBe("mutated from swarm 1");
    expect(describeNode(t.nodes.get(2)!)).toBe("8 new random swarms");
  });
});
