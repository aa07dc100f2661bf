import { describe, expect, it } from "vitest";
import { barChart, boundsChart, entropyChart, linePath } from "../src/charts";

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

describe("boundsChart", () => {
  const series = [
    { time_s: 0.5, lower: -20, upper: 40 },
    { time_s: 1.0, lower: 10, upper: 25 },
    { time_s: 1.5, lower: 18, upper: 21 },
    { time_s: 2.0, lower: 19.3, upper: 19.4 },
  ];
  it("draws both bounds and the gap between them, and says where they ended", () => {
    const svg = boundsChart(series);
    expect(svg).toContain('class="line-upper"');
    expect(svg).toContain('class="line-lower"');
    expect(svg).toContain('class="gap-band"');
    expect(svg).toContain('data-points="4"');
    expect(svg).toContain('data-lower="19.3"');
    expect(svg).toContain('data-upper="19.4"');
    expect(svg).toContain("2.0 s");
  });
  it("scales to the last half of the solve, so the closing gap is readable", () => {
    const svg = boundsChart(series);
    // The last half spans [18, 21]: the axis labels lie just outside it, not at -20 and 40.
    const ticks = [...svg.matchAll(/class="tick">([-0-9.]+)</g)].map((m) => Number(m[1]));
    expect(ticks[0]).toBeGreaterThan(21);
    expect(ticks[0]).toBeLessThan(22);
    expect(ticks[1]).toBeLessThan(18);
    expect(ticks[1]).toBeGreaterThan(17);
  });
  it("is empty without points and survives a single converged point", () => {
    expect(boundsChart([])).toBe("");
    expect(boundsChart([{ time_s: 0, lower: 1, upper: 1 }])).toContain('data-points="1"');
  });
});

describe("linePath with a lower end", () => {
  it("maps [yMin, yMax] onto the box", () => {
    expect(linePath([{ x: 0, y: 10 }, { x: 1, y: 20 }], 100, 50, 1, 20, 10)).toBe("M0.0,50.0 L100.0,0.0");
  });
});
