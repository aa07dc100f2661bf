// An Aspect Transition Graph (Sec. 3.2, aspectlab.atg/1) as a picture, laid out in layers by
// dagre (@dagrejs/dagre) as Figs. 3.3-3.5 draw it: aspects as boxes naming the programs that
// read + there, one per line, with the prior; actions as arrows labelled with the action and
// P(x'|x,a), thicker where more probable. The labels are nodes of the layout, so they overlap
// neither the aspects nor each other. With a live overlay (the /atg channel of a running task:
// where the robot is on the graph, Fig. 3.4) each aspect shows the belief's mass on it instead
// of its prior, the most probable one outlined, and the last action's transitions drawn bold.
import dagre from "@dagrejs/dagre";

import { esc } from "./html";

import type { components } from "./api_types.gen";

// aspectlab.atg/1, as server/openapi.json defines it.
export type Atg = components["schemas"]["Atg"];
export type AtgNode = Atg["nodes"][number];
export type AtgEdge = Atg["edges"][number];

export interface AtgOverlay {
  mass: Record<string, number>; // the belief's mass on each aspect
  action?: string; // the action that led here
  step: number;
  expected?: Record<string, number>; // where the filter expected that action to lead (Eq. 4.1)
  from?: Record<string, number>; // the belief's mass before the action: the plan's edges start there
  trail?: TrailStep[]; // the transitions executed so far, traced on the graph
  plan?: TrailStep[]; // a plan's path over the aspects, drawn in red (Figs. 3.4, 3.5)
}

// One executed transition, as the filter saw it: from the likeliest aspect before the action to
// the likeliest after.
export interface TrailStep {
  from: string;
  to: string;
  action: string;
}

const likeliestOf = (mass: Record<string, number>) => {
  let best = "", p = -1;
  for (const [a, v] of Object.entries(mass)) if (v > p) [best, p] = [a, v];
  return best;
};

// The trail of an episode's steps (each with the action that led to it and the belief after).
export function trailOf(steps: { action?: string | null; aspects: Record<string, number> }[]): TrailStep[] {
  const out: TrailStep[] = [];
  for (let k = 1; k < steps.length; k++) {
    const action = steps[k].action;
    const from = likeliestOf(steps[k - 1].aspects), to = likeliestOf(steps[k].aspects);
    if (action && from && to && from !== to) out.push({ from, to, action });
  }
  return out;
}

// An aspect's fill for the belief's mass on it (or its prior): white at 0 to blue at 1.
export function massFill(v: number): string {
  const m = Math.max(0, Math.min(1, v));
  return `rgb(${Math.round(255 - 140 * m)},${Math.round(255 - 80 * m)},255)`;
}

// Aspects the action was expected to reach with at least this mass are marked as the plan's.
export const EXPECTED_MASS = 0.05;

export interface Box {
  x: number; // centre
  y: number;
  width: number;
  height: number;
}
export interface AtgLayout {
  width: number;
  height: number;
  nodes: Map<string, Box & { lines: string[] }>;
  edges: { edge: AtgEdge; points: { x: number; y: number }[]; label: Box & { text: string } }[];
}

// Text sizes as drawn (font sizes 11 and 10), a little generous so the boxes hold the text.
const NODE_FONT = 11, EDGE_FONT = 10, LINE = 13;
const textWidth = (s: string, font: number) => s.length * font * 0.62;

// An aspect's name as lines: split at '+' (the programs reading +), no line longer than ~24.
export function nameLines(aspect: string): string[] {
  const lines: string[] = [];
  for (const part of aspect.split("+")) {
    const last = lines.length - 1;
    if (last >= 0 && lines[last].length + 1 + part.length <= 24) lines[last] += `+${part}`;
    else lines.push(part);
  }
  return lines;
}

// Only transitions between two drawn aspects; a self-loop (the action changes nothing) is left out.
const drawn = (g: Atg) => {
  const names = new Set(g.nodes.map((n) => n.aspect));
  return g.edges.filter((e) => names.has(e.from) && names.has(e.to) && e.from !== e.to);
};

export function layoutAtg(g: Atg): AtgLayout {
  const graph = new dagre.graphlib.Graph({ multigraph: true });
  graph.setGraph({ rankdir: "TB", nodesep: 30, ranksep: 46, edgesep: 14, marginx: 12, marginy: 12 });
  graph.setDefaultEdgeLabel(() => ({}));
  for (const n of g.nodes) {
    const lines = nameLines(n.aspect);
    const width = Math.max(56, ...lines.map((l) => textWidth(l, NODE_FONT))) + 14;
    graph.setNode(n.aspect, { width, height: LINE * (lines.length + 1) + 10, lines });
  }
  const edges = drawn(g);
  edges.forEach((e, i) => {
    const text = `${e.action} ${e.p.toFixed(2)}`;
    graph.setEdge(e.from, e.to, { width: textWidth(text, EDGE_FONT) + 6, height: 14, labelpos: "c", text }, `e${i}`);
  });
  dagre.layout(graph);
  const nodes = new Map<string, Box & { lines: string[] }>();
  for (const n of g.nodes) {
    const v = graph.node(n.aspect);
    nodes.set(n.aspect, { x: v.x ?? 0, y: v.y ?? 0, width: v.width, height: v.height, lines: v.lines as string[] });
  }
  const laid = edges.map((e, i) => {
    const l = graph.edge(e.from, e.to, `e${i}`);
    return {
      edge: e,
      points: l.points ?? [],
      label: { x: l.x ?? 0, y: l.y ?? 0, width: l.width ?? 0, height: l.height ?? 0, text: l.text as string },
    };
  });
  const { width = 0, height = 0 } = graph.graph();
  return { width, height, nodes, edges: laid };
}

// Labels get a white outline so they stay legible where arrows cross them.
const halo = `paint-order="stroke" stroke="#fff" stroke-width="3"`;

// The hover text's full P(γ = + | x), likeliest first (Eq. 3.1): what the aspect means.
const pPlusLines = (n: AtgNode) => {
  const p = (n as { p_plus?: Record<string, number> }).p_plus;
  if (!p) return "";
  return (
    "\nP(+ | x): " +
    Object.entries(p)
      .sort((a, b) => b[1] - a[1])
      .map(([program, v]) => `${esc(program)} ${v.toFixed(2)}`)
      .join(", ")
  );
};

export function atgSvg(g: Atg, live?: AtgOverlay): string {
  const layout = layoutAtg(g);
  const shown = (n: AtgNode) => (live ? (live.mass[n.aspect] ?? 0) : n.prior);
  let likeliest = "";
  if (live) for (const n of g.nodes) if (!likeliest || shown(n) > (live.mass[likeliest] ?? 0)) likeliest = n.aspect;
  const edges = layout.edges
    .map(({ edge: e, points, label }) => {
      const onPath = (steps?: TrailStep[]) => steps?.some((t) => t.from === e.from && t.to === e.to && t.action === e.action) ?? false;
      const taken = (live?.action === e.action && (!live.from || (live.from[e.from] ?? 0) >= EXPECTED_MASS)) || onPath(live?.plan);
      const width = ((taken ? 2 : 0.6) + 2.4 * e.p).toFixed(2);
      const traced = onPath(live?.trail);
      const colour = taken ? "#c53030" : traced ? "#2d3748" : "#718096"; // the plan in red, as Figs. 3.4 and 3.5 draw it
      const d = points.map((p, k) => `${k ? "L" : "M"}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join(" ");
      return (
        `<g class="atg-edge${taken ? " taken" : ""}${traced ? " traced" : ""}" data-from="${esc(e.from)}" data-to="${esc(e.to)}" data-action="${esc(e.action)}">` +
        `<path d="${d}" fill="none" stroke="${colour}" stroke-opacity="0.8" stroke-width="${width}" ` +
        `stroke-linejoin="round"${traced && !taken ? ` stroke-dasharray="6 3"` : ""} marker-end="url(#atg-arrow${taken ? "-plan" : ""})"/>` +
        `<text x="${label.x.toFixed(1)}" y="${(label.y + 3.5).toFixed(1)}" font-size="${EDGE_FONT}" text-anchor="middle" ${halo}>${esc(label.text)}</text></g>`
      );
    })
    .join("");
  const nodes = g.nodes
    .map((n) => {
      const b = layout.nodes.get(n.aspect)!;
      const v = shown(n), outlined = live && n.aspect === likeliest;
      const expected = (live?.expected?.[n.aspect] ?? 0) >= EXPECTED_MASS;
      const top = b.y - b.height / 2;
      const text = b.lines
        .map((l, k) => `<tspan x="${b.x.toFixed(1)}" y="${(top + 5 + LINE * (k + 1)).toFixed(1)}">${esc(l)}</tspan>`)
        .join("");
      return (
        `<g class="atg-node${outlined ? " likeliest" : ""}${expected ? " expected" : ""}" data-aspect="${esc(n.aspect)}" data-mass="${v.toFixed(4)}">` +
        `<title>${esc(n.aspect)}: + ${esc(n.plus.join(" "))}${pPlusLines(n)}</title>` +
        `<rect x="${(b.x - b.width / 2).toFixed(1)}" y="${top.toFixed(1)}" width="${b.width.toFixed(1)}" height="${b.height.toFixed(1)}" rx="8" ` +
        `fill="${massFill(v)}" stroke="${outlined ? "#1a202c" : "#2b6cb0"}" stroke-width="${outlined ? 4 : 1}"/>` +
        (expected
          ? `<rect x="${(b.x - b.width / 2 - 4).toFixed(1)}" y="${(top - 4).toFixed(1)}" width="${(b.width + 8).toFixed(1)}" ` +
            `height="${(b.height + 8).toFixed(1)}" rx="10" fill="none" stroke="#c53030" stroke-width="2" stroke-dasharray="5 3"/>`
          : "") +
        `<text font-size="${NODE_FONT}" text-anchor="middle">${text}</text>` +
        `<text x="${b.x.toFixed(1)}" y="${(top + 5 + LINE * (b.lines.length + 1)).toFixed(1)}" font-size="${EDGE_FONT}" ` +
        `text-anchor="middle" font-weight="bold">${v.toFixed(2)}</text></g>`
      );
    })
    .join("");
  const w = Math.ceil(layout.width), h = Math.ceil(layout.height);
  return (
    `<svg class="atg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}" role="img"${live ? ` data-live-step="${live.step}"` : ""} ` +
    `aria-label="aspect transition graph of ${esc(g.object)} in ${esc(g.model)}">` +
    `<defs><marker id="atg-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">` +
    `<path d="M0,0 L10,5 L0,10 z" fill="#718096"/></marker>` +
    `<marker id="atg-arrow-plan" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">` +
    `<path d="M0,0 L10,5 L0,10 z" fill="#c53030"/></marker></defs>${edges}${nodes}</svg>`
  );
}

// An ATG planner's run as a path: from the aspect believed before each action to the one believed
// before the next (the last action, the goal's, leads off the path).
export function planPath(plan: string[], believed: string[]): TrailStep[] {
  const out: TrailStep[] = [];
  for (let k = 0; k + 1 < believed.length && k < plan.length; k++)
    if (believed[k] !== believed[k + 1]) out.push({ from: believed[k], to: believed[k + 1], action: plan[k] });
  return out;
}
