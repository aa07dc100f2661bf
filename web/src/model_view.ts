// The model inspector's pure parts: a stored aspectlab.model/1 document (core/model/model_json.hpp)
// as pictures and tables — P(γ = + | x) per aspect and program as a heat map (Eq. 3.1's
// observation model), each object's transitions P(x' | x, a) per action, where the model came
// from — and what changed between two versions.
import { esc } from "./html";

export interface ModelDoc {
  name: string;
  description?: string;
  programs: { name: string; kind: string }[];
  aspects: { name: string; p_plus: Record<string, number> }[];
  objects: { name: string; prior: Record<string, number>; transitions: Record<string, Record<string, Record<string, number>>> }[];
  provenance?: Record<string, unknown>;
}

// White at 0 to dark blue at 1.
export const shade = (p: number): string => {
  const v = Math.max(0, Math.min(1, p));
  return `rgb(${Math.round(255 - 215 * v)},${Math.round(255 - 165 * v)},${Math.round(255 - 75 * v)})`;
};
const ink = (p: number) => (p > 0.55 ? "#fff" : "#1a202c");

export function pPlusHeatmapSvg(m: ModelDoc): string {
  const cell = 30, rowH = 18, labelW = Math.min(340, 7 * Math.max(8, ...m.aspects.map((a) => a.name.length))), headH = 90;
  const w = labelW + m.programs.length * cell + 10, h = headH + m.aspects.length * rowH + 6;
  const heads = m.programs
    .map((p, j) => {
      const x = labelW + j * cell + cell / 2;
      return `<text transform="translate(${x},${headH - 6}) rotate(-60)" font-size="10">${esc(p.name)}</text>`;
    })
    .join("");
  const rows = m.aspects
    .map((a, i) => {
      const y = headH + i * rowH;
      const cells = m.programs
        .map((p, j) => {
          const v = a.p_plus[p.name] ?? 0;
          return (
            `<rect x="${labelW + j * cell}" y="${y}" width="${cell - 1}" height="${rowH - 1}" fill="${shade(v)}" data-program="${esc(p.name)}" data-p="${v.toFixed(3)}">` +
            `<title>P(${esc(p.name)} = + | ${esc(a.name)}) = ${v.toFixed(3)}</title></rect>` +
            `<text x="${labelW + j * cell + cell / 2}" y="${y + 12}" font-size="8" text-anchor="middle" fill="${ink(v)}">${v.toFixed(2).replace(/^0/, "")}</text>`
          );
        })
        .join("");
      return `<g class="heat-row" data-aspect="${esc(a.name)}"><text x="${labelW - 6}" y="${y + 12}" font-size="10" text-anchor="end">${esc(a.name)}</text>${cells}</g>`;
    })
    .join("");
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" class="heatmap-pplus" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}" font-family="sans-serif" role="img" ` +
    `aria-label="P(+ | aspect) for each program">${heads}${rows}</svg>`
  );
}

export function actionsOf(m: ModelDoc, object: string): string[] {
  return Object.keys(m.objects.find((o) => o.name === object)?.transitions ?? {});
}

// One object's transition table for one action: rows the aspects it leaves, columns those it reaches.
export function transitionTable(m: ModelDoc, object: string, action: string): { from: string[]; to: string[]; p: (f: string, t: string) => number } {
  const table = m.objects.find((o) => o.name === object)?.transitions[action] ?? {};
  const from = Object.keys(table).sort();
  const to = [...new Set(from.flatMap((f) => Object.keys(table[f])))].sort();
  return { from, to, p: (f, t) => table[f]?.[t] ?? 0 };
}

// The provenance flattened to "a.b" keys, in order.
export function provenanceEntries(p: unknown, prefix = ""): [string, string][] {
  if (p === null || typeof p !== "object" || Array.isArray(p)) return prefix ? [[prefix, JSON.stringify(p)]] : [];
  return Object.entries(p as Record<string, unknown>).flatMap(([k, v]) => {
    const key = prefix ? `${prefix}.${k}` : k;
    return v !== null && typeof v === "object" && !Array.isArray(v) ? provenanceEntries(v, key) : [[key, typeof v === "string" ? v : JSON.stringify(v)]];
  });
}

export interface Change {
  what: string; // e.g. "box1: PULL x3 → x4", "x2: P(GRASP = +)", "prior of x0 for box1"
  before: number | null; // null: not in that version
  after: number | null;
}

export interface ModelDiff {
  programs: { added: string[]; removed: string[] };
  aspects: { added: string[]; removed: string[] };
  observation: Change[]; // P(+ | x) of aspects in both
  priors: Change[];
  transitions: Change[];
  provenance: { key: string; before: string | null; after: string | null }[];
}

// An aspect by what it means: its name without the learner's "xN:" number (which two learning
// runs give differently), unless two aspects of the model mean the same.
export function aspectKeys(m: ModelDoc): Map<string, string> {
  const meaning = (n: string) => n.replace(/^x\d+:/, "");
  const count = new Map<string, number>();
  for (const a of m.aspects) count.set(meaning(a.name), (count.get(meaning(a.name)) ?? 0) + 1);
  return new Map(m.aspects.map((a) => [a.name, count.get(meaning(a.name)) === 1 ? meaning(a.name) : a.name]));
}

// The model with every aspect named by its key.
function byMeaning(m: ModelDoc): ModelDoc {
  const key = aspectKeys(m);
  const k = (n: string) => key.get(n) ?? n;
  const rename = <V>(r: Record<string, V>) => Object.fromEntries(Object.entries(r).map(([n, v]) => [k(n), v]));
  return {
    ...m,
    aspects: m.aspects.map((a) => ({ ...a, name: k(a.name) })),
    objects: m.objects.map((o) => ({
      ...o,
      prior: rename(o.prior),
      transitions: Object.fromEntries(Object.entries(o.transitions).map(([act, t]) => [act, rename(Object.fromEntries(Object.entries(t).map(([f, to]) => [f, rename(to)])))])),
    })),
  };
}

// What differs from a to b, larger changes first (changes below `tolerance` left out); aspects
// are matched by what they mean (aspectKeys).
export function modelDiff(before: ModelDoc, after: ModelDoc, tolerance = 0.01): ModelDiff {
  const a = byMeaning(before), b = byMeaning(after);
  const names = (xs: { name: string }[]) => new Set(xs.map((x) => x.name));
  const minus = (x: Set<string>, y: Set<string>) => [...x].filter((v) => !y.has(v)).sort();
  const pa = names(a.programs), pb = names(b.programs), aa = names(a.aspects), ab = names(b.aspects);
  const byChange = (x: Change, y: Change) => Math.abs((y.after ?? 0) - (y.before ?? 0)) - Math.abs((x.after ?? 0) - (x.before ?? 0));
  const changed = (what: string, before: number | undefined, after: number | undefined): Change | null => {
    const x = before ?? null, y = after ?? null;
    if (x === null && y === null) return null;
    return Math.abs((y ?? 0) - (x ?? 0)) >= tolerance ? { what, before: x, after: y } : null;
  };
  const observation: Change[] = [];
  for (const x of a.aspects) {
    const y = b.aspects.find((v) => v.name === x.name);
    if (!y) continue;
    for (const p of new Set([...Object.keys(x.p_plus), ...Object.keys(y.p_plus)])) {
      const c = changed(`${x.name}: P(${p} = +)`, x.p_plus[p], y.p_plus[p]);
      if (c) observation.push(c);
    }
  }
  const priors: Change[] = [], transitions: Change[] = [];
  for (const o of new Set([...a.objects.map((x) => x.name), ...b.objects.map((x) => x.name)])) {
    const x = a.objects.find((v) => v.name === o), y = b.objects.find((v) => v.name === o);
    for (const s of new Set([...Object.keys(x?.prior ?? {}), ...Object.keys(y?.prior ?? {})])) {
      const c = changed(`${o}: prior of ${s}`, x?.prior[s], y?.prior[s]);
      if (c) priors.push(c);
    }
    for (const act of new Set([...Object.keys(x?.transitions ?? {}), ...Object.keys(y?.transitions ?? {})])) {
      const tx = x?.transitions[act] ?? {}, ty = y?.transitions[act] ?? {};
      for (const f of new Set([...Object.keys(tx), ...Object.keys(ty)]))
        for (const t of new Set([...Object.keys(tx[f] ?? {}), ...Object.keys(ty[f] ?? {})])) {
          const c = changed(`${o}: ${act} ${f} → ${t}`, tx[f]?.[t], ty[f]?.[t]);
          if (c) transitions.push(c);
        }
    }
  }
  const ea = new Map(provenanceEntries(a.provenance ?? {})), eb = new Map(provenanceEntries(b.provenance ?? {}));
  const provenance = [...new Set([...ea.keys(), ...eb.keys()])]
    .filter((k) => ea.get(k) !== eb.get(k))
    .map((k) => ({ key: k, before: ea.get(k) ?? null, after: eb.get(k) ?? null }));
  return {
    programs: { added: minus(pb, pa), removed: minus(pa, pb) },
    aspects: { added: minus(ab, aa), removed: minus(aa, ab) },
    observation: observation.sort(byChange),
    priors: priors.sort(byChange),
    transitions: transitions.sort(byChange),
    provenance,
  };
}
