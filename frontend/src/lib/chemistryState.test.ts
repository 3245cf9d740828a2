import { describe, expect, it } from "vitest";
import type { Tile } from "../api/client";
import { advanceRefused, NO_CHEMISTRY, selectionText, showingNode, toggled } from "./chemistryState";

const tiles = Array.from({ length: 8 }, (_, k) => ({ key: `t${k}`, gif_url: `/g/${k}.gif` }) as Tile);
const shown = showingNode(NO_CHEMISTRY, 5, 2, tiles);

describe("chemistry state", () => {
  it("selects up to two swarms and refuses a third with a message", () => {
    const one = toggled(shown, 1);
    expect(one.changed).toBe(true);
    const two = toggled(one.state, 4).state;
    expect(two.selected).toEqual([1, 4]);
    const three = toggled(two, 6);
    expect(three.changed).toBe(false);
    expect(three.state.selected).toEqual([1, 4]);
    expect(three.state.message).toMatch(/At most 2 swarms/);
    expect(toggled(three.state, 1).state.message).toBe(""); // a deselect clears it
  });

  it("refuses Advance without a selection and allows it with one", () => {
    expect(advanceRefused(shown)?.message).toBe("Select 1 or 2 swarms first, then Advance.");
    expect(advanceRefused(toggled(shown, 0).state)).toBeNull();
  });

  it("clears the selection when another node is shown", () => {
    const st = showingNode(toggled(shown, 3).state, 6, 3, tiles);
    expect(st).toMatchObject({ shown: 6, shownNumber: 3, selected: [], ready: true, loading: false });
  });

  it("says what is selected", () => {
    expect(selectionText([])).toBe("Select 1 or 2 swarms to advance.");
    expect(selectionText([0])).toBe("Selected: swarm 1");
    expect(selectionText([1, 4])).toBe("Selected: swarms 2 and 5");
  });
});
