import { describe, expect, it } from "vitest";
import { animationProblem, animationUrl, controllersUrl, robotQuery } from "./exports";

describe("export links", () => {
  it("builds the animation URL from a render's GIF URL", () => {
    const url = animationUrl("/api/renders/abc123.gif", { format: "mp4", fps: 30, size: 400 });
    expect(url).toBe("/api/renders/abc123/animation?format=mp4&fps=30&size=400");
  });
  it("names what is wrong with the options", () => {
    expect(animationProblem({ format: "mp4", fps: 25, size: 300 })).toBe("");
    expect(animationProblem({ format: "mp4", fps: 25, size: 301 })).toMatch(/even/);
    expect(animationProblem({ format: "gif", fps: 55, size: 300 })).toMatch(/Frame rate/);
    expect(animationProblem({ format: "webm", fps: 25, size: 20 })).toMatch(/Size/);
  });
  it("leaves empty robot fields to the preset", () => {
    const form = { robot: "e-puck", wheel_radius: "", wheel_base: " 0.06 ", max_wheel_speed: "", dead_zone: "0.5", speed_scale: "" };
    expect(robotQuery(form)).toEqual({ robot: "e-puck", wheel_base: "0.06", dead_zone: "0.5" });
    expect(controllersUrl(7, { ...form, robot: "custom" }, "csv")).toBe("/api/discoveries/7/controllers?wheel_base=0.06&dead_zone=0.5&format=csv");
  });
});
