// Browser end-to-end test of the lab's other pages and views, in Debian's headless Chromium on a
// real server: the planner comparison (run from the page, intervals, distributions, confusion
// matrices, CSV/SVG/PNG), a learning run's live curve and findings, the model inspector on the
// model it learned (heat map, transitions, provenance, a diff against the shipped model), the
// SEARCHTRACK policy graph, the layout at 1366x768 and 1920x1080, and the page's state when the
// server goes away and comes back. Saves a screenshot of each under build/e2e.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import test from "node:test";
import assert from "node:assert/strict";

import { e2eOut, freePort, launchBrowser, runLab, startServer } from "./lab_server.mjs";

const outDir = e2eOut;

const noHorizontalScroll = (page) =>
  page.evaluate(() => document.documentElement.scrollWidth <= document.documentElement.clientWidth);

async function stop(server) {
  if (server.exitCode !== null) return;
  server.kill("SIGTERM");
  await new Promise((r) => server.once("exit", r));
}

test("comparison, learning, model inspector, layout and reconnection", { timeout: 600000 }, async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "aspectlab-pages-"));
  mkdirSync(outDir, { recursive: true });
  const port = await freePort();
  let server = await startServer(port, dir);
  const browser = await launchBrowser();
  const base = `http://127.0.0.1:${port}`;
  const rest = async (p) => (await fetch(base + p)).json();
  try {
    const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    await page.goto(base + "/");
    await page.waitForSelector("#ws-state[data-state=connected]", { timeout: 15000 });
    assert.ok(await noHorizontalScroll(page), "the lab fits 1366 px without scrolling sideways");

    // ---------------------------------------------------------------- planner comparison
    await page.click("#page-compare");
    await page.waitForSelector("#cmp-form");
    assert.equal(new URL(page.url()).hash, "#compare");
    await page.fill("#cmp-trials", "40");
    await page.click("#cmp-run"); // mi, pomdp and random on the model world
    await page.waitForFunction(() => document.querySelectorAll("#cmp-tasks li[data-status=SUCCEEDED]").length === 3, null,
                               { timeout: 180000 });
    await page.waitForFunction(() => document.querySelectorAll("#cmp-intervals .cmp-row").length === 3, null, { timeout: 15000 });
    const stored = (await rest("/api/v1/experiments?name=box-recognition")).experiments;
    assert.equal(stored.length, 3);
    for (const e of stored) {
      const row = page.locator(`#cmp-intervals .cmp-row[data-experiment='${e.id}']`);
      assert.equal(Number(await row.getAttribute("data-accuracy")), e.summary.accuracy, "the page shows the stored accuracy");
      assert.equal(Number(await row.getAttribute("data-low")), e.summary.accuracy_ci95[0]);
      assert.equal(Number(await row.getAttribute("data-high")), e.summary.accuracy_ci95[1]);
      const bars = page.locator(`#cmp-histograms .cmp-histogram[data-experiment='${e.id}'] rect[data-actions]`);
      let trials = 0;
      for (const n of await bars.evaluateAll((rs) => rs.map((r) => Number(r.dataset.trials)))) trials += n;
      assert.equal(trials, 40, "the distribution of actions counts every trial");
    }
    assert.equal(await page.locator("#cmp-confusions table.confusion").count(), 3);
    assert.ok(await noHorizontalScroll(page), "the comparison fits 1366 px");
    await page.screenshot({ path: path.join(outDir, "compare.png"), fullPage: true });
    const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#cmp-csv")]);
    const lines = readFileSync(await csv.path(), "utf8").trim().split("\n");
    assert.equal(lines.length, 4, "a header and one row per experiment");
    const head = lines[0].split(",");
    for (const line of lines.slice(1)) {
      const row = Object.fromEntries(head.map((h, i) => [h, line.split(",")[i]]));
      const e = stored.find((x) => x.id === Number(row.experiment_id));
      assert.equal(Number(row.accuracy), e.summary.accuracy);
      assert.equal(row.planner, e.parameters.planner);
    }
    const [svg] = await Promise.all([page.waitForEvent("download"), page.click("#cmp-svg")]);
    assert.match(readFileSync(await svg.path(), "utf8"), /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    const [png] = await Promise.all([page.waitForEvent("download"), page.click("#cmp-png")]);
    assert.deepEqual([...readFileSync(await png.path()).subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], "a PNG file");
    // Unticking one leaves two side by side.
    await page.locator(`#cmp-stored tr[data-experiment='${stored[0].id}'] input`).uncheck();
    assert.equal(await page.locator("#cmp-intervals .cmp-row").count(), 2);

    // ---------------------------------------------------------------- a learning run, live
    await page.click("#page-lab");
    await page.selectOption("#exp-name", "learn");
    await page.selectOption("#exp-scene", "two-boxes");
    await page.fill("#exp-trials", "40");
    await page.click("#exp-run");
    await page.waitForFunction(() => Number(document.getElementById("learning-chart")?.dataset.points ?? 0) >= 3, null,
                               { timeout: 120000 });
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED] .exp-learn", { timeout: 120000 });
    assert.match(await page.textContent("#learning-info"), /explored 40 of 40 episodes/);
    await page.screenshot({ path: path.join(outDir, "learning.png"), fullPage: true });
    const task = (await rest("/api/v1/tasks")).tasks.find((t) => t.request.name === "learn");
    const learnedId = task.result.model_id;
    assert.ok(learnedId > 0, "the learned model was stored");

    // ---------------------------------------------------------------- the model inspector on it
    await page.click("#exp-result a.inspect-model");
    await page.waitForSelector(`#model-summary[data-model='${learnedId}']`, { timeout: 10000 });
    const learned = (await rest(`/api/v1/models/${learnedId}`)).model;
    assert.equal(await page.locator("#model-heatmap .heat-row").count(), learned.aspects.length, "a heat-map row per aspect");
    assert.equal(await page.locator("#model-heatmap rect[data-program]").count(), learned.aspects.length * learned.programs.length);
    const provenance = await page.textContent("#model-provenance");
    assert.match(provenance, /scene\s*two-boxes/);
    assert.match(provenance, /episodes\s*40/);
    const rows = await page.locator("#model-transitions tbody tr").count();
    assert.ok(rows > 0, "a transition table");
    for (const sum of await page.locator("#model-transitions tbody tr").evaluateAll((trs) =>
      trs.map((tr) => [...tr.querySelectorAll("td")].reduce((a, td) => a + Number(td.dataset.p), 0))))
      assert.ok(Math.abs(sum - 1) < 0.01, `each row of P(x' | x, a) sums to 1 (${sum})`);
    // Against the shipped two-boxes model (learned from 720 episodes): what changed.
    const shipped = (await rest("/api/v1/scenarios")).scenarios.find((s) => s.name === "two-boxes").model_id;
    await page.selectOption("#inspect-against", String(shipped));
    await page.waitForSelector("#model-diff[data-same=false]");
    assert.match(await page.textContent("#model-diff"), /episodes\s*720\s*40/);
    assert.ok(await noHorizontalScroll(page), "the inspector fits 1366 px");
    await page.screenshot({ path: path.join(outDir, "models.png"), fullPage: true });

    // ---------------------------------------------------------------- SEARCHTRACK, live and as a graph
    await page.click("#page-lab");
    await page.selectOption("#exp-name", "searchtrack");
    await page.fill("#exp-trials", "20");
    await page.click("#exp-run");
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED] svg.policy-graph", { timeout: 120000 });
    assert.ok(Number(await page.getAttribute("#learning-chart", "data-points")) >= 1, "the live curve of steps to track");
    assert.ok((await page.locator("#exp-result svg.policy-graph .atg-node").count()) >= 2);
    assert.ok(Number(await page.getAttribute("#learning-search", "data-presentations")) > 0, "Fig. 2.1b, live");
    await page.screenshot({ path: path.join(outDir, "searchtrack.png"), fullPage: true });

    // ---------------------------------------------------------------- a sweep, run beside the server into its store
    const sweepFile = path.join(dir, "sweep.json");
    writeFileSync(sweepFile, JSON.stringify({
      name: "e2e",
      experiments: [{ experiment: "box-recognition", shards: 2, parameters: { trials: 20, seed: 1 }, grid: { planner: ["mi", "random"] } }],
    }));
    const swept = runLab(["sweep", sweepFile, "--engine", "local", "--workers", "2", "--db", path.join(dir, "e2e.db"),
                          "--out", path.join(dir, "sweeps")]);
    assert.equal(swept.status, 0, swept.stderr);
    await page.click("#sweeps-refresh");
    await page.waitForSelector("#sweeps-list li.sweep[data-finished=true]", { timeout: 15000 });
    assert.equal(await page.locator("#sweeps-list .sweep-bar rect[data-state=succeeded]").count(), 1);
    assert.equal(await page.textContent("#sweeps-list .sweep-progress"), "4 of 4 tasks succeeded");
    const sweepLines = await page.locator("#sweeps-list .sweep-experiment").allTextContents();
    assert.equal(sweepLines.length, 2);
    const storedSweep = await rest(`/api/v1/sweeps/${await page.getAttribute("#sweeps-list li.sweep", "data-sweep")}`);
    for (const [i, e] of storedSweep.experiments.entries()) {
      assert.ok(sweepLines[i].includes(`shards 2/2`), sweepLines[i]);
      assert.ok(sweepLines[i].includes(`accuracy ${e.shards.findings.accuracy.toFixed(3)}`), `${sweepLines[i]} against the store`);
    }
    await page.locator("[data-panel=sweeps]").screenshot({ path: path.join(outDir, "sweeps.png") });

    // ---------------------------------------------------------------- 1920x1080
    await page.setViewportSize({ width: 1920, height: 1080 });
    for (const p of ["#page-lab", "#page-compare", "#page-models"]) {
      await page.click(p);
      assert.ok(await noHorizontalScroll(page), `${p} fits 1920 px`);
    }
    await page.click("#page-lab");
    await page.screenshot({ path: path.join(outDir, "lab-1920.png") });

    // ---------------------------------------------------------------- the server goes away and comes back
    await stop(server);
    await page.waitForSelector("#ws-state[data-state=down]", { timeout: 10000 });
    await page.waitForSelector("#offline:not([hidden])");
    await page.screenshot({ path: path.join(outDir, "offline.png") });
    server = await startServer(port, dir);
    await page.waitForSelector("#ws-state[data-state=connected]", { timeout: 20000 });
    assert.ok(await page.locator("#offline").isHidden(), "the notice goes once connected again");
    assert.deepEqual(errors.filter((e) => !/ERR_CONNECTION_REFUSED|WebSocket/.test(e)), [], "no script errors in the page");
  } finally {
    await browser.close();
    await stop(server);
    rmSync(dir, { recursive: true, force: true });
  }
});
