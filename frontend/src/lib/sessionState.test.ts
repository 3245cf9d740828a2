import { describe, expect, it } from "vitest";
import type { SessionState } from "../api/client";
import { applyEvent, progressOf, type ProgressEvent } from "./sessionState";

/** An Automated session still building its archive (no representatives yet). */
function building(): SessionState {
  const s: Partial<SessionState> = {
    id: 7,
    mode: "automated",
    status: "running",
    seed: 0,
    taxonomy_id: 1,
    generation: 0,
    generation_number: 0,
    discovery_count: 0,
    current: null,
    progress: { generations_done: 0, generations_total: 10, simulations_done: 0, phase: "simulating", queue_position: null },
  };
  return s as SessionState;
}

const queued: ProgressEvent = { type: "progress", session_id: 7, generations_done: 0, generations_total: 10, simulations_done: 0, phase: "queued", queue_position: 2 };

describe("applyEvent", () => {
  it("keeps every field of a progress event, queue_position included", () => {
    const s = applyEvent(building(), queued);
    expect(s.progress).toEqual({ generations_done: 0, generations_total: 10, simulations_done: 0, phase: "queued", queue_position: 2 });
  });

  it("takes a progress event's fields and none of the event's own", () => {
    expect(progressOf({ ...queued, simulations_done: 40, phase: "simulating", queue_position: null })).toEqual({
      generations_done: 0,
      generations_total: 10,
      simulations_done: 40,
      phase: "simulating",
      queue_position: null,
    });
  });

  it("leaves the state it was given as it was", () => {
    const before = building();
    const after = applyEvent(before, queued);
    expect(before.progress.phase).toBe("simulating");
    expect(after).not.toBe(before);
  });

  it("counts the discoveries a discoveries event reports", () => {
    expect(applyEvent(building(), { type: "discoveries", session_id: 7, discovery_count: 3 }).discovery_count).toBe(3);
  });

  it("returns the same state for events that carry no state", () => {
    const s = building();
    expect(applyEvent(s, { type: "status", session_id: 7, status: "running" } as never)).toBe(s);
  });
});
