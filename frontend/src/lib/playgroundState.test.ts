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

describe("the editor under another capability model", () => {
  const load = async () => {
    const { THREE } = await import("./testModels");
    const { layoutOf } = await import("./models");
    const { withLayout, controllerGenes, splitGenes, angleGenes, sliderRange } = await import("./playgroundState");
    return { layout: layoutOf(THREE), withLayout, controllerGenes, splitGenes, angleGenes, sliderRange };
  };

  it("switches to the model's example genome and N, and groups its genes by type", async () => {
    const { layout, withLayout, controllerGenes, splitGenes, angleGenes } = await load();
    const st = withLayout({ ...start, agents: "48" }, layout);
    expect(st.genome).toHaveLength(14);
    expect([st.agents, st.seed, st.textError]).toEqual(["24", "1", ""]);
    expect(controllerGenes(layout, 2)).toEqual([[8, 9], [10, 11]]);
    expect(splitGenes(layout)).toEqual([12, 13]);
    expect(angleGenes(layout)).toEqual([]);
    expect(countsText(st)).toBe("8 type-A, 8 type-B and 8 type-C agents");
  });

  it("moves a type's count and keeps every later type at least one agent", async () => {
    const { layout, withLayout, sliderRange } = await load();
    const st = withLayout(start, layout);
    expect(sliderRange(layout, 12)).toEqual({ min: 1, max: 22, step: 1 });
    const moved = slid(st, 12, 4);
    expect(sliderValue(moved.genome, 12, layout)).toBe("4");
    expect(countsText(moved)).toBe("4 type-A, 8 type-B and 12 type-C agents");
    const capped = slid(moved, 13, 22); // type A keeps 4, so type B gets at most 19
    expect(countsText(capped)).toBe("4 type-A, 19 type-B and 1 type-C agents");
    expect(capped.text.endsWith("4/24, 19/24]")).toBe(true);
  });

  it("says why a genome of another model does not fit", async () => {
    const { layout, withLayout } = await load();
    const st = typed(withLayout(start, layout), "[0.9, 1.0, 0.7, 0.7, 0.9, -0.7, 1.0, 0.8, 8/24]");
    expect(st.textError).toMatch(/exactly 14 genes \[t0_s0_left, .*t1_fraction\], got 9/);
    expect(st.genome).toHaveLength(14);
  });

  it("edits a two-sensor model's four states and its angle gene by index", async () => {
    const { withLayout, angleGenes, sliderRange, controllerGenes } = await load();
    const angles = Array.from({ length: 15 }, (_, k) => ((k - 7) * Math.PI) / 8);
    const l = { names: [...[0, 1, 2, 3].flatMap((s) => [`t0_s${s}_left`, `t0_s${s}_right`]), "sensor1_angle"], nTypes: 1, nStates: 4, nAgents: 24, wheel: [-1, 1], angles };
    const st = withLayout(start, l);
    expect(controllerGenes(l, 0)).toHaveLength(4);
    expect(angleGenes(l)).toEqual([8]);
    expect(sliderRange(l, 8)).toEqual({ min: 0, max: 14, step: 1 });
    const turned = slid(st, 8, 9);
    expect(turned.genome[8]).toBe((2 * Math.PI) / 8);
    expect(sliderValue(turned.genome, 8, l)).toBe("9");
    expect(countsText(st)).toBe("24 type-A agents");
  });
});
