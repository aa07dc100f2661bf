// The latest `aspectlab report` (docs/report, served at /report/): its Markdown page rendered
// with marked, its plots' relative addresses resolved against the report's folder.
import { marked } from "marked";

export function reportHtml(markdown: string, base = "/report/"): string {
  const html = marked.parse(markdown, { async: false }) as string;
  // <img src="plot.svg"> and <a href="x.json"> are relative to the report, not to the dashboard.
  return html.replace(/(<(?:img|a)\b[^>]*?\s(?:src|href)=")(?![a-z]+:|\/|#)([^"]+)"/g, `$1${base}$2"`);
}
