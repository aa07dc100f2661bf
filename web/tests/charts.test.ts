import { describe, expect, it } from "vitest";
import { barChart } from "../src/charts";

describe("barChart", () => {
  it("orders bars by probability and marks the truth", () => {
    const svg = barChart({ box1: 0.2, box2: 0.8 }, { truth: "box2" });
    expect(svg.indexOf('data-name="box2"')).toBeLessThan(svg.indexOf('data-name="box1"'));
    expect(svg).toContain("box2 (truth)");
    expect(svg).toContain('data-p="0.8000"');
  });
  it("escapes names", () => {
    expect(barChart({ "<b>": 1 })).toContain("&lt;b&gt;");
  });
  it("limits the number of bars", () => {
    const svg = barChart({ a: 0.1, b: 0.2, c: 0.3, d: 0.4 }, { limit: 2 });
    expect(svg.match(/class="bar"/g)).toHaveLength(2);
  });
});
