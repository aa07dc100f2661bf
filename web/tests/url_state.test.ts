import { describe, expect, it } from "vitest";

import { formatUrlState, parseUrlState } from "../src/url_state";

describe("the address of what is on show", () => {
  it("reads a trial and a step, and the page from the hash", () => {
    expect(parseUrlState("?trial=12&step=3")).toEqual({ trial: 12, step: 3, page: "lab" });
    expect(parseUrlState("?trial=12&step=0", "#models")).toEqual({ trial: 12, step: 0, page: "models" });
    expect(parseUrlState("", "#compare")).toEqual({ trial: null, step: null, page: "compare" });
  });
  it("ignores what is not a trial id or a step", () => {
    expect(parseUrlState("?trial=0")).toEqual({ trial: null, step: null, page: "lab" });
    expect(parseUrlState("?trial=-4&step=2").trial).toBeNull();
    expect(parseUrlState("?trial=1e3").trial).toBeNull();
    expect(parseUrlState("?trial=7&step=x")).toEqual({ trial: 7, step: null, page: "lab" });
    expect(parseUrlState("?step=2")).toEqual({ trial: null, step: null, page: "lab" }); // a step without a trial
    expect(parseUrlState("", "#elsewhere").page).toBe("lab");
  });
  it("writes what it reads back", () => {
    for (const s of [
      { trial: 5, step: 2, page: "lab" as const },
      { trial: 5, step: null, page: "models" as const },
      { trial: null, step: null, page: "compare" as const },
    ]) {
      const url = new URL(formatUrlState(s), "http://h/");
      expect(parseUrlState(url.search, url.hash)).toEqual(s);
    }
    expect(formatUrlState({ trial: null, step: null, page: "lab" }, "/lab/")).toBe("/lab/");
  });
});
