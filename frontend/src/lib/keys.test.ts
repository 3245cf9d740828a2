import { describe, expect, it } from "vitest";
import { digitShortcuts, matchShortcut, parseAction, type Shortcut } from "./keys";
import { backoffDelay } from "./backoff";

const SC: Shortcut[] = [...digitShortcuts(8, "toggle", "select"), { keys: ["Enter"], action: "advance", description: "Advance" }, { keys: ["b"], action: "back", description: "Back" }];

describe("matchShortcut", () => {
  it("maps digits, Enter and letters (any case)", () => {
    expect(matchShortcut({ key: "3" }, SC)).toBe("toggle:2");
    expect(matchShortcut({ key: "Enter" }, SC)).toBe("advance");
    expect(matchShortcut({ key: "B" }, SC)).toBe("back");
    expect(matchShortcut({ key: "9" }, SC)).toBeNull();
  });
  it("ignores keys typed into fields and modifier chords", () => {
    expect(matchShortcut({ key: "b", targetTag: "INPUT" }, SC)).toBeNull();
    expect(matchShortcut({ key: "b", targetTag: "textarea" }, SC)).toBeNull();
    expect(matchShortcut({ key: "b", targetEditable: true }, SC)).toBeNull();
    expect(matchShortcut({ key: "b", ctrlKey: true }, SC)).toBeNull();
  });
  it("parses actions", () => {
    expect(parseAction("toggle:7")).toEqual(["toggle", 7]);
    expect(parseAction("advance")).toEqual(["advance", null]);
  });
});

describe("backoffDelay", () => {
  it("doubles up to the cap, with bounded jitter", () => {
    const none = { random: () => 0 };
    expect([0, 1, 2, 3].map((a) => backoffDelay(a, none))).toEqual([500, 1000, 2000, 4000]);
    expect(backoffDelay(20, none)).toBe(10000);
    expect(backoffDelay(0, { random: () => 0.999 })).toBeLessThanOrEqual(600);
    expect(backoffDelay(50, { random: () => 0.999 })).toBe(10000);
  });
});
