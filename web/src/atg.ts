// An Aspect Transition Graph (Sec. 3.2, aspectlab.atg/1) as a picture: aspects on a circle,
// each labelled with its name and prior; actions as arrows from aspect to aspect, labelled with
// the action and P(x'|x,a), thicker where more probable. Two arrows between one pair of aspects
// bend to opposite sides so neither hides the other. With a live overlay (the /atg channel of a
// running task, Fig. 3.4's picture of where the robot is) each aspect is shaded by the belief's
// mass on it instead of its prior, the most probable one outlined, and the last action's
// transitions drawn bold.
import { esc } from "./html";

import type { components } from "./api_types.gen";

// aspectlab.atg/1, as server/openapi.json defines it.
export type Atg = components["schemas"]["Atg"];
export type AtgNode = Atg["nodes"][number];
export type AtgEdge = Atg["edges"][number];

// Labels get a white outline so they stay legible where arrows cross them.
const halo = `paint-order="stroke" stroke="#fff" stroke-width="3"`;

export interface AtgOverlay {
  mass: Record<string, number>; // the belief's mass on each aspect
  action?: string; // the action that led here
  step: number;
}

export function atgSvg(g: Atg, size = 560, live?: AtgOverlay): string {
  const shown = (n: AtgNode) => (live ? (live.mass[n.aspect] ?? 0) : n.prior);
  let likeliest = "";
  if (live) for (const n of g.nodes) if (!likeliest || shown(n) > (live.mass[likeliest] ?? 0)) likeliest = n.aspect;
  const c = size / 2, ring = size / 2 - 70, r = 26;
  const at = new Map<string, { x: number; y: number }>();
  g.nodes.forEach((n, i) => {
    const a = (2 * Math.PI * i) / Math.max(1, g.nodes.length) - Math.PI / 2;
    at.set(n.aspect, { x: c + ring * Math.cos(a), y: c + ring * Math.sin(a) });
  });
  // Several actions between the same pair: fan them out by bending each a little more.
  const seen = new Map<string, number>();
  const edges = g.edges
    .filter((e) => at.has(e.from) && at.has(e.to) && e.from !== e.to)
    .map((e) => {
      const a = at.get(e.from)!, b = at.get(e.to)!;
      const key = `${e.from}\u0000${e.to}`;
      const k = seen.get(key) ?? 0;
      seen.set(key, k + 1);
      const dx = b.x - a.x, dy = b.y - a.y, len = Math.hypot(dx, dy) || 1;
      const nx = -dy / len, ny = dx / len, bend = 28 + 22 * k;
      const mx = (a.x + b.x) / 2 + nx * bend, my = (a.y + b.y) / 2 + ny * bend;
      // end the arrow on the node's rim, not its centre
      const ex = b.x - ((b.x - mx) / Math.hypot(b.x - mx, b.y - my)) * r;
      const ey = b.y - ((b.y - my) / Math.hypot(b.x - mx, b.y - my)) * r;
      const taken = live?.action === e.action;
      const width = ((taken ? 2 : 0.6) + 2.4 * e.p).toFixed(2);
      return (
        `<g class="atg-edge${taken ? " taken" : ""}" data-from="${esc(e.from)}" data-to="${esc(e.to)}" data-action="${esc(e.action)}">` +
        `<path d="M${a.x.toFixed(1)},${a.y.toFixed(1)} Q${mx.toFixed(1)},${my.toFixed(1)} ${ex.toFixed(1)},${ey.toFixed(1)}" ` +
        `fill="none" stroke="#c53030" stroke-opacity="0.75" stroke-width="${width}" marker-end="url(#atg-arrow)"/>` +
        `<text x="${((a.x + b.x) / 2 + nx * bend * 0.55).toFixed(1)}" y="${((a.y + b.y) / 2 + ny * bend * 0.55).toFixed(1)}" ` +
        `font-size="10" text-anchor="middle" ${halo}>${esc(e.action)} ${e.p.toFixed(2)}</text></g>`
      );
    })
    .join("");
  const nodes = g.nodes
    .map((n) => {
      const { x, y } = at.get(n.aspect)!;
      const label = n.aspect.length > 22 ? `${n.aspect.slice(0, 21)}…` : n.aspect;
      const v = shown(n), outlined = live && n.aspect === likeliest;
      return (
        `<g class="atg-node${outlined ? " likeliest" : ""}" data-aspect="${esc(n.aspect)}" data-mass="${v.toFixed(4)}"><title>${esc(n.aspect)}: + ${esc(n.plus.join(" "))}</title>` +
        `<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="${r}" fill="rgb(${Math.round(255 - 140 * v)},${Math.round(255 - 80 * v)},255)" stroke="${outlined ? "#1a202c" : "#2b6cb0"}" stroke-width="${outlined ? 4 : 1}"/>` +
        `<text x="${x.toFixed(1)}" y="${(y + r + 12).toFixed(1)}" font-size="11" text-anchor="middle" ${halo}>${esc(label)}</text>` +
        `<text x="${x.toFixed(1)}" y="${(y + 4).toFixed(1)}" font-size="10" text-anchor="middle">${v.toFixed(2)}</text></g>`
      );
    })
    .join("");
  return (
    `<svg class="atg" viewBox="0 0 ${size} ${size}" width="${size}" height="${size}" role="img"${live ? ` data-live-step="${live.step}"` : ""} ` +
    `aria-label="aspect transition graph of ${esc(g.object)} in ${esc(g.model)}">` +
    `<defs><marker id="atg-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">` +
    `<path d="M0,0 L10,5 L0,10 z" fill="#c53030"/></marker></defs>${edges}${nodes}</svg>`
  );
}
