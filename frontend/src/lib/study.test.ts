import { describe, expect, it } from "vitest";
import type { BudgetUse, QuestionnairePublic } from "../api/client";
import { budgetText, clock, collectAnswers, durationStat, durationText, remaining, sentence, statText, useText } from "./study";

const use = (over: Partial<BudgetUse>): BudgetUse => ({
  generations_used: null, generations_limit: null, pages_used: null, pages_limit: null,
  started_at: null, deadline: null, remaining_s: null, reached: false, time_up: false, why: null, ...over,
});

describe("budgets", () => {
  it("says what a condition allows", () => {
    expect(budgetText({ generations: 5, pages: null, minutes: 10 }, "swarm-chemistry")).toBe("5 generations, 10 minutes");
    expect(budgetText({ generations: null, pages: 1, minutes: 0.5 }, "hil-rand")).toBe("1 page, 30 seconds");
    expect(budgetText({ generations: 1, pages: null, minutes: null }, "guided")).toBe("1 round");
    expect(budgetText({ generations: null, pages: null, minutes: null }, "hil-ns")).toBe("until the last generation");
    expect(budgetText({ generations: null, pages: null, minutes: null }, "swarm-chemistry")).toBe("");
  });

  it("counts down from the deadline, rounding up", () => {
    const deadline = "2030-01-01T00:05:00Z";
    const now = Date.parse("2030-01-01T00:00:59.2Z");
    expect(remaining(use({ deadline }), now)).toBeCloseTo(240.8);
    expect(clock(240.8)).toBe("4:01");
    expect(clock(0.2)).toBe("0:01");
    expect(clock(-3)).toBe("0:00");
    expect(remaining(use({ deadline }), Date.parse("2031-01-01T00:00:00Z"))).toBe(0);
    expect(remaining(use({}), now)).toBeNull();
  });

  it("says what is used of the part in progress", () => {
    expect(useText(use({ generations_used: 2, generations_limit: 5 }), 190)).toBe("Generation 2 of 5 · 3:10 left");
    expect(useText(use({ pages_used: 1, pages_limit: 19 }), null)).toBe("Page 1 of 19");
    expect(useText(use({ generations_used: 2, generations_limit: 2 }), null, "guided")).toBe("Round 2 of 2");
    expect(useText(use({ generations_used: 4 }), null)).toBe("Generation 4");
  });
});

describe("questionnaire answers", () => {
  const q: QuestionnairePublic = {
    items: [
      { kind: "likert", id: "ease", text: "Easy?", scale: 5, low: "", high: "", required: true },
      { kind: "free-text", id: "why", text: "Why?", required: false, max_length: 5 },
      { kind: "likert", id: "fun", text: "Fun?", scale: 3, low: "", high: "", required: false },
    ],
  };

  it("sends numbers for scales and trimmed texts, leaving out empty optional ones", () => {
    expect(collectAnswers(q, { ease: "4", why: "  because it moved ", fun: "" })).toEqual({ answers: { ease: 4, why: "becau" }, missing: [] });
  });

  it("names the required items without an answer", () => {
    expect(collectAnswers(q, { why: "x" }).missing).toEqual(["Easy?"]);
    expect(collectAnswers(q, { ease: "9" }).missing).toEqual(["Easy?"]);
  });
});

describe("statText", () => {
  it("shows mean ± standard error with n, or a dash", () => {
    expect(statText({ n: 3, mean: 1.6667, se: 0.3333 })).toBe("1.67 ± 0.33 (n = 3)");
    expect(statText({ n: 0, mean: null, se: null })).toBe("—");
  });
});

describe("durations", () => {
  it("reads seconds under two minutes, minutes above", () => {
    expect(durationText(44.6)).toBe("45 s");
    expect(durationText(750)).toBe("12.5 min");
    expect(durationText(null)).toBe("—");
    expect(durationStat({ n: 2, mean: 30, se: 4.2 })).toBe("30 ± 4 s (n = 2)");
    expect(durationStat({ n: 3, mean: 600, se: 60 })).toBe("10.0 ± 1.0 min (n = 3)");
    expect(sentence("you have seen all")).toBe("You have seen all");
  });
});
