// Time series drawn by uPlot (a small, fast canvas chart library): entropy over steps, the
// solver's bounds over time. One chart per element, resized to it and fed new data in place.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";

export interface Series {
  label: string;
  stroke: string;
  fill?: string;
}

export class TimeChart {
  private plot: uPlot | null = null;
  private observer: ResizeObserver;

  constructor(
    private el: HTMLElement,
    private xLabel: string,
    private series: Series[],
    private height = 150,
  ) {
    this.observer = new ResizeObserver(() => this.plot?.setSize({ width: this.width(), height: this.height }));
    this.observer.observe(el);
  }

  destroy(): void {
    this.observer.disconnect();
    this.plot?.destroy();
    this.plot = null;
  }

  private width(): number {
    return Math.max(200, this.el.clientWidth || 420);
  }

  // x and one array per series; an empty x clears the chart.
  setData(x: number[], ys: number[][], scaleY?: { min: number; max: number }): void {
    this.el.dataset.points = String(x.length);
    if (!x.length) {
      this.plot?.destroy();
      this.plot = null;
      return;
    }
    const data = [x, ...ys] as uPlot.AlignedData;
    if (!this.plot) {
      this.plot = new uPlot(
        {
          width: this.width(),
          height: this.height,
          legend: { show: true, live: false },
          cursor: { drag: { x: false, y: false } },
          scales: { x: { time: false }, y: scaleY ? { range: () => [scaleY.min, scaleY.max] } : {} },
          axes: [{ label: this.xLabel }, {}],
          series: [{ label: this.xLabel }, ...this.series.map((s) => ({ ...s, width: 2, points: { show: true } }))],
        },
        data,
        this.el,
      );
    } else {
      if (scaleY) this.plot.setScale("y", scaleY);
      this.plot.setData(data);
    }
  }
}
