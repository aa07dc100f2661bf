import { describe, expect, it } from "vitest";
import { reportHtml } from "../src/report";

describe("reportHtml", () => {
  it("renders the report's tables and points its plots at the report's folder", () => {
    const html = reportHtml(
      "## Figs. 4.6\n\n| plan | trials |\n|---|---:|\n| PULL ROTATE-X | 36 |\n\n![MI plans](figs-4.6-4.7-plans.svg)\n\n[all](results.json) [up](/x) [web](https://a.b)\n",
    );
    expect(html).toContain("<h2");
    expect(html).toContain("<td>PULL ROTATE-X</td>");
    expect(html).toContain('src="/report/figs-4.6-4.7-plans.svg"');
    expect(html).toContain('href="/report/results.json"');
    expect(html).toContain('href="/x"');
    expect(html).toContain('href="https://a.b"');
  });
});
