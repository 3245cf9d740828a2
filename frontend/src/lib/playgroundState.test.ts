import { describe, expect, it } from "vitest";
import { EXAMPLE_GENOME } from "./genome";
import { countsText, editor, sliderValue, slid, typed, withServerRunSize } from "./playgroundState";

const start = editor(EXAMPLE_GENOME, "1", "", "");

describe("playground editor", () => {
  it("reads the paper's notation and moves the sliders", () => {
    const st = typed(start, "[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 6/24]");
    expect(st.textError).toBe("");
    expect(sliderValue(st.genome, 1)).toBe("-0.7");
    expect(sliderValue(st.genome, 8)).toBe("6");
  });

  it("keeps a bad text as typed, says why, and leaves the genome", () => {
    const st = typed(start, "[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 1.5, 6/24]");
    expect(st.text).toContain("1.5");
    expect(st.textError).toMatch(/gene 7 \(vB_r1\) is a wheel velocity in \[-1, 1\]/);
    expect(st.genome).toEqual(EXAMPLE_GENOME);
  });

  it("rewrites the text from a slider and clears an error", () => {
    const st = slid(typed(start, "nonsense"), 8, 12);
    expect(st.text.endsWith("12/24]")).toBe(true);
    expect(st.textError).toBe("");
    expect(slid(start, 0, 0.3500001).genome[0]).toBe(0.35);
  });

  it("counts the agents of each type for the run size", () => {
    expect(countsText(start)).toBe("");
    expect(countsText({ ...typed(start, "[0.5, -0.7, 0.9, -0.5, 0.7, 1.0, 1.0, 0.5, 6/24]"), agents: "24" })).toBe("6 type-A (red) and 18 type-B (green) agents");
  });

  it("takes the server's run size where the link gave none", () => {
    const st = withServerRunSize({ ...start, steps: "300" }, { n_agents: 24, steps: 1200 }, [2, 200], [1, 20000]);
    expect([st.agents, st.steps, st.agentLimits]).toEqual(["24", "300", [2, 200]]);
  });
});
