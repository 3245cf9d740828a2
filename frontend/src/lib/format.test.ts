import { describe, expect, it } from "vitest";
import type { Progress } from "../api/client";
import { aheadText, AWARE_NAMES, errorDetail, formatNumber, generationText, sourceText } from "./format";

describe("formatting", () => {
  it("shows numbers compactly", () => {
    expect(formatNumber(0.123456)).toBe("0.123");
    expect(formatNumber(null)).toBe("–");
    expect(formatNumber(Number.NaN)).toBe("–");
    expect(formatNumber(0.00002)).toBe("2.0e-5");
  });
  it("counts generations from 1 for people", () => {
    expect(generationText(0, 50)).toBe("Generation 1 of 50");
    expect(generationText(4, null)).toBe("Generation 5");
  });
  it("says how far the search runs ahead", () => {
    const p: Progress = { generations_done: 4, generations_total: 50, simulations_done: 400, phase: "simulating" };
    expect(aheadText(1, p)).toBe("2 generations ready ahead, simulating generation 5");
    expect(aheadText(3, { ...p, phase: "done" })).toBe("0 generations ready ahead, search finished");
    expect(aheadText(3, { ...p, phase: "queued", queue_position: 2 })).toBe("0 generations ready ahead, queued behind 2 other searches");
  });
  it("names the 15 type-aware features", () => {
    expect(AWARE_NAMES).toHaveLength(15);
    expect(AWARE_NAMES[5]).toBe("B: speed");
  });
  it("says where a discovery came from", () => {
    expect(sourceText({ mode: "swarm-chemistry", session_id: 3, generation: 0, tile: 4 })).toBe("Swarm Chemistry session 3, generation 1, swarm 5");
    expect(sourceText({ mode: "hil-rand", session_id: 2, generation: 1, tile: 0 })).toBe("HIL-Rand session 2, page 2, swarm 1");
    expect(sourceText({ mode: null, session_id: null, generation: null, tile: null })).toBe("Playground");
  });
  it("reads the server's error sentences", () => {
    expect(errorDetail(422, { detail: "steps: must be >= 1" }, "x")).toBe("steps: must be >= 1");
    expect(errorDetail(422, { detail: [{ msg: "a" }, { msg: "b" }] }, "x")).toBe("a; b");
    expect(errorDetail(500, "oops", "500 Internal Server Error")).toBe("500 Internal Server Error");
  });
});
