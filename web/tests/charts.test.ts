import { describe, expect, it } from "vitest";
import { barChart, entropyChart, linePath } from "../src/charts";

describe("linePath", () => {
  it("scales points into the box with y pointing up", () => {
    expect(linePath([{ x: 0, y: 0 }, { x: 2, y: 1 }], 100, 50, 2, 1)).toBe("M0.0,50.0 L100.0,0.0");
  });
  it("clamps values above yMax and is empty without points", () => {
    expect(linePath([{ x: 1, y: 5 }], 10, 10, 1, 1)).toBe("M10.0,0.0");
    expect(linePath([], 10, 10, 1, 1)).toBe("");
  });
});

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

describe("entropyChart", () => {
  it("draws one dot per step", () => {
    const svg = entropyChart([{ step: 0, object: 1, state: 3 }, { step: 1, object: 0.5, state: 2 }], 20);
    expect(svg.match(/<circle/g)).toHaveLength(2);
  });
});
