import { describe, expect, it } from "vitest";
import { parseRoute, routePath, SCREENS } from "./router";

describe("parseRoute", () => {
  it("maps / to HIL-NS and every screen's path to its view", () => {
    expect(parseRoute("/").view).toBe("hil-ns");
    for (const s of SCREENS) expect(parseRoute(s.path).view).toBe(s.view);
  });
  it("reads session ids on session screens and taxonomy ids", () => {
    expect(parseRoute("/swarm-chemistry/12")).toMatchObject({ view: "swarm-chemistry", id: 12 });
    expect(parseRoute("/guided/7")).toMatchObject({ view: "guided", id: 7 });
    expect(parseRoute("/taxonomy/3/")).toMatchObject({ view: "taxonomy", id: 3 });
    expect(parseRoute("/studies/4")).toMatchObject({ view: "studies", id: 4 });
    expect(parseRoute("/studies")).toMatchObject({ view: "studies", id: null });
  });
  it("refuses ids where they mean nothing and unknown paths", () => {
    expect(parseRoute("/gallery/3").view).toBe("not-found");
    expect(parseRoute("/hil-ns/abc").view).toBe("not-found");
    expect(parseRoute("/nowhere").view).toBe("not-found");
    expect(parseRoute("/hil-ns/1/2").view).toBe("not-found");
  });
  it("keeps the query", () => {
    expect(parseRoute("/playground", "?genome=%5B0.1%5D&seed=2").query).toEqual({ genome: "[0.1]", seed: "2" });
  });
});

describe("routePath", () => {
  it("round-trips with parseRoute", () => {
    const path = routePath("playground", null, { seed: "4", genome: "[1,2]" });
    const [p, q] = path.split("?");
    expect(parseRoute(p, `?${q}`)).toMatchObject({ view: "playground", query: { seed: "4", genome: "[1,2]" } });
    expect(routePath("hil-rand", 7)).toBe("/hil-rand/7");
  });
});
