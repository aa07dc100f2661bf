// What the address says is on show: `/?trial=ID&step=K` opens a stored trial at a step; the
// page's own address, the browser's history and deep links all go through these two.
export interface UrlState {
  trial: number | null;
  step: number | null;
  page: "lab" | "compare" | "models";
}

const positive = (v: string | null, allowZero = false): number | null => {
  if (v === null || !/^\d+$/.test(v)) return null;
  const n = Number(v);
  return Number.isSafeInteger(n) && (allowZero ? n >= 0 : n > 0) ? n : null;
};

export function parseUrlState(search: string, hash = ""): UrlState {
  const q = new URLSearchParams(search);
  const trial = positive(q.get("trial"));
  const page = hash === "#compare" ? "compare" : hash === "#models" ? "models" : "lab";
  return { trial, step: trial === null ? null : positive(q.get("step"), true), page };
}

export function formatUrlState(s: UrlState, pathname = "/"): string {
  const q = new URLSearchParams();
  if (s.trial !== null) {
    q.set("trial", String(s.trial));
    if (s.step !== null) q.set("step", String(s.step));
  }
  const search = q.toString();
  return `${search ? `?${search}` : pathname}${s.page === "lab" ? "" : `#${s.page}`}`;
}
