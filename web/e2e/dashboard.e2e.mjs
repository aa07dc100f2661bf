// Browser end-to-end test: a real `aspectlab serve` on a free loopback port with a
// temporary database, driven through Debian's headless Chromium by playwright-core.
// Starts a recognition task from the dashboard, waits for the trace to show the recognised
// object, checks it against the trial's truth, opens the stored trial, runs a trial in the
// simulated world and watches its camera, then a pomdp trial whose solve is drawn; saves
// screenshots.
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import test from "node:test";
import assert from "node:assert/strict";
import { McapIndexedReader, TempBuffer } from "@mcap/core";

import { e2eOut, freePort, launchBrowser, startServer } from "./lab_server.mjs";

const outDir = e2eOut;

// Shows the ATG panel on the stored model of this name, once the panel lists it.
async function showAtgOf(page, name) {
  const optionValue = (n) =>
    [...document.querySelectorAll("#atg-model option")].find((o) => o.textContent?.includes(` ${n} v`))?.value ?? null;
  await page.waitForFunction(optionValue, name);
  const id = await page.evaluate(optionValue, name);
  await page.selectOption("#atg-model", id);
  await page.waitForSelector(`#atg[data-model='${id}'] svg.atg`, { timeout: 10000 });
}

test("dashboard runs a recognition task live and shows the stored trial", async () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), "aspectlab-e2e-"));
  mkdirSync(outDir, { recursive: true });
  const port = await freePort();
  const server = await startServer(port, dir);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    const base = `http://127.0.0.1:${port}`;
    await page.goto(base + "/");
    await page.waitForSelector("#ws-state[data-state=connected]", { timeout: 15000 });

    await page.selectOption("#scenario", "two-boxes");
    await page.selectOption("#planner", "mi");
    await page.selectOption("#object", "box2");
    await page.fill("#seed", "7");
    await page.fill("#delay", "150");
    // The ATG panel on the two-boxes model: the live task's /atg shades it as the belief moves.
    await showAtgOf(page, "two-boxes");
    await page.click("#start");
    await page.waitForSelector("#atg svg.atg[data-live-step]", { timeout: 30000 });
    assert.equal(await page.locator("#atg svg .atg-node.likeliest").count(), 1, "the likeliest aspect outlined");
    assert.match(await page.textContent("#atg-info"), /^live: task 1, step \d+/);

    // The trace fills in live, then the result line names the recognised object.
    await page.waitForSelector("#trace-body tr[data-step='1']", { timeout: 30000 });
    const result = await page.waitForSelector("#result[data-recognized]", { timeout: 30000 });
    const recognized = await result.getAttribute("data-recognized");
    const shownTruth = await result.getAttribute("data-truth");
    await page.screenshot({ path: path.join(outDir, "dashboard.png"), fullPage: true });

    // The built app's own files: the icon the page names, served with its type.
    const icon = await fetch(`${base}/favicon.ico`);
    assert.equal(icon.status, 200);
    assert.equal(icon.headers.get("content-type"), "image/x-icon");

    // The truth comes from the server's stored trial, not from the page.
    const task = await (await fetch(`${base}/api/v1/tasks/1`)).json();
    assert.equal(task.status, "SUCCEEDED");
    const trial = await (await fetch(`${base}/api/v1/trials/${task.trial_id}`)).json();
    assert.equal(trial.result.truth, "box2", "the object presented was the one asked for");
    assert.equal(shownTruth, trial.result.truth);
    assert.equal(recognized, trial.result.recognized);
    assert.equal(recognized, trial.result.truth, "MI recognises box2 with seed 7");
    const rows = await page.locator("#trace-body tr").count();
    assert.equal(rows, trial.steps, "one trace row per stored step");

    // The stored trial appears in the list and opens into the same view.
    const row = page.locator(`#trials-body tr[data-trial='${trial.id}']`);
    await row.waitFor({ timeout: 10000 });
    await row.click();
    await page.waitForFunction(() => document.getElementById("view-label")?.textContent?.startsWith("stored trial"));
    assert.equal(await page.locator("#trace-body tr").count(), trial.steps);
    await page.screenshot({ path: path.join(outDir, "stored-trial.png"), fullPage: true });

    // A trial in the simulated world: the camera view shows the rendered frames as they come.
    await page.selectOption("#world", "sim");
    await page.selectOption("#object", "box1");
    await page.fill("#seed", "3");
    await page.fill("#delay", "0");
    await page.click("#start");
    await page.waitForFunction(() => Number(document.getElementById("camera")?.dataset.frames ?? 0) >= 3, null,
                               { timeout: 60000 });
    const size = await page.$eval("#camera", (img) => [img.naturalWidth, img.naturalHeight]);
    assert.deepEqual(size, [640, 480], "the camera frame is the scene camera's image");
    assert.match(await page.textContent("#camera-info"), /perception sees/);
    // Beside it the same world in 3D, moving with the simulation: the box with its tags, the
    // table, the robot's links and the camera's frustum.
    await page.waitForFunction(() => Number(document.getElementById("scene-view")?.dataset.updates ?? 0) >= 3, null,
                               { timeout: 60000 });
    // The ATG (on the two-boxes model, still chosen) shades as the sim task's belief moves.
    await page.waitForFunction(() => /^live: task 2, step \d+/.test(document.getElementById("atg-info")?.textContent ?? ""), null,
                               { timeout: 60000 });
    assert.equal(await page.locator("#atg svg .atg-node.likeliest").count(), 1);
    const entities = (await page.getAttribute("#scene-view", "data-entities")).split(" ");
    for (const e of ["box1", "table", "camera"]) assert.ok(entities.includes(e), `${e} in the 3D scene: ${entities}`);
    assert.ok(entities.some((e) => e.includes(":link")), "the robot's links in the 3D scene");
    assert.ok(await page.$eval("#scene-view canvas", (c) => c.width > 0 && c.height > 0));
    await page.screenshot({ path: path.join(outDir, "sim-camera.png"), fullPage: true });
    const simResult = await page.waitForSelector("#result[data-recognized]", { timeout: 120000 });
    const simTask = await (await fetch(`${base}/api/v1/tasks/2`)).json();
    assert.equal(simTask.request.world, "sim");
    assert.equal(await simResult.getAttribute("data-truth"), "box1");
    await page.screenshot({ path: path.join(outDir, "sim-result.png"), fullPage: true });

    // The stored sim trial downloads as MCAP, written in the page by @mcap/core: read back, it
    // has the live stream's channels and schemas, one message per stored step on /belief and
    // /atg, and every stored camera frame.
    for (let i = 0; i < 100 && (await (await fetch(`${base}/api/v1/tasks/2`)).json()).status !== "SUCCEEDED"; i++)
      await new Promise((r) => setTimeout(r, 100));
    const simTrial = (await (await fetch(`${base}/api/v1/tasks/2`)).json()).trial_id;
    const simRow = page.locator(`#trials-body tr[data-trial='${simTrial}']`);
    await simRow.waitFor({ timeout: 10000 });
    await simRow.click();
    await page.waitForSelector("#trial-export:not([hidden])");
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#trial-mcap")]);
    assert.equal(download.suggestedFilename(), `aspectlab-trial-${simTrial}.mcap`);
    const mcapPath = path.join(outDir, download.suggestedFilename());
    await download.saveAs(mcapPath);
    const reader = await McapIndexedReader.Initialize({ readable: new TempBuffer(readFileSync(mcapPath)) });
    const schemaOf = Object.fromEntries(
      [...reader.channelsById.values()].map((c) => [c.topic, reader.schemasById.get(c.schemaId).name]));
    const live = Object.fromEntries(
      (await (await fetch(`${base}/api/v1/trials/${simTrial}/messages`)).json()).channels.map((c) => [c.topic, c.schema_name]));
    assert.deepEqual(schemaOf, live, "the file's channels and schemas are the live stream's");
    assert.equal(schemaOf["/camera"], "foxglove.CompressedImage");
    const counts = {};
    let lastTime = -1n;
    for await (const m of reader.readMessages()) {
      const topic = reader.channelsById.get(m.channelId).topic;
      counts[topic] = (counts[topic] ?? 0) + 1;
      assert.ok(m.logTime >= lastTime, "messages in time order");
      lastTime = m.logTime;
    }
    const storedSteps = (await (await fetch(`${base}/api/v1/trials/${simTrial}/steps`)).json()).steps.length;
    assert.equal(counts["/belief"], storedSteps);
    assert.equal(counts["/atg"], storedSteps);
    assert.equal(counts["/plan/trace"], storedSteps + 1, "each step and the result");
    assert.ok(counts["/camera"] > 0 && counts["/camera"] === counts["/scene"], JSON.stringify(counts));
    assert.match(await page.textContent("#trial-mcap-info"), /messages on 5 channels/);

    // The stored sim trial shows its stored camera: the last step's frame, and a trace row's
    // frame when the row is clicked.
    await page.waitForSelector("#camera-panel:not([hidden])");
    assert.match(await page.textContent("#camera-info"), new RegExp(`stored frame at step ${storedSteps - 1}`));
    await page.click("#trace-body tr[data-step='0']");
    assert.match(await page.textContent("#camera-info"), /stored frame at step 0/);
    assert.match(await page.textContent("#camera-info"), /t = 0\.\d\d s simulated/);
    // The arrow keys step through the stored trial: row, camera and the ATG (on the trial's
    // model) follow the step.
    await page.locator("#view-label").click();
    await page.keyboard.press("ArrowRight");
    await page.waitForSelector("#trace-body tr.selected[data-step='1']");
    assert.match(await page.textContent("#camera-info"), /stored frame at step 1/);
    await page.waitForSelector("#atg svg.atg[data-live-step='1']");
    assert.match(await page.textContent("#atg-info"), new RegExp(`^stored trial ${simTrial}, step 1`));
    // The scrubber moves every panel together: belief, entropy, trace, camera, 3D scene, ATG.
    assert.equal(await page.getAttribute("#belief-objects", "data-step"), "1");
    assert.equal(await page.getAttribute("#entropy", "data-points"), "2", "the entropy curve up to step 1");
    assert.match(await page.textContent("#scrub-label"), new RegExp(`^step 1 of ${storedSteps - 1}$`));
    const sceneBefore = await page.getAttribute("#scene-view", "data-updates");
    await page.click("#scrub-back");
    await page.waitForSelector("#trace-body tr.selected[data-step='0']");
    assert.equal(await page.getAttribute("#belief-objects", "data-step"), "0");
    assert.notEqual(await page.getAttribute("#scene-view", "data-updates"), sceneBefore, "the 3D scene moved to step 0");
    assert.equal(new URL(page.url()).searchParams.get("step"), "0", "the address names the step on show");
    // Space plays the trial to its end.
    await page.locator("#view-label").click();
    await page.keyboard.press(" ");
    await page.waitForSelector(`#trace-body tr.selected[data-step='${storedSteps - 1}']`, { timeout: 20000 });
    await page.waitForFunction(() => document.getElementById("scrub-play")?.textContent?.trim() === "▶");
    await page.screenshot({ path: path.join(outDir, "replay.png"), fullPage: true });
    // A deep link opens a stored trial at a step, with every panel there.
    await page.goto(`${base}/?trial=${simTrial}&step=1`);
    await page.waitForSelector("#trace-body tr.selected[data-step='1']", { timeout: 15000 });
    await page.waitForFunction(() => /stored frame at step 1/.test(document.getElementById("camera-info")?.textContent ?? ""));
    await page.waitForFunction(() => Number(document.getElementById("scene-view")?.dataset.updates ?? 0) >= 1);
    assert.equal(await page.getAttribute("#belief-objects", "data-step"), "1");
    await page.screenshot({ path: path.join(outDir, "deep-link-step.png"), fullPage: true });

    // Deep links and history: /?trial=ID opens that trial; back returns to the one before.
    await page.goto(`${base}/?trial=${simTrial}`);
    await page.waitForFunction((id) => document.getElementById("view-label")?.textContent?.startsWith(`stored trial ${id}:`), simTrial);
    await page.locator(`#trials-body tr[data-trial='${trial.id}']`).click();
    await page.waitForFunction((id) => document.getElementById("view-label")?.textContent?.startsWith(`stored trial ${id}:`), trial.id);
    assert.equal(new URL(page.url()).searchParams.get("trial"), String(trial.id));
    await page.goBack();
    await page.waitForFunction((id) => document.getElementById("view-label")?.textContent?.startsWith(`stored trial ${id}:`), simTrial);
    // The page was loaded afresh: connected again, and the form back to two-boxes.
    await page.waitForSelector("#ws-state[data-state=connected]", { timeout: 15000 });
    await page.selectOption("#scenario", "two-boxes");
    await page.fill("#delay", "150");

    // A first pomdp task solves the recognition POMDP: its bounds are drawn as they close in.
    await page.selectOption("#world", "model");
    await page.selectOption("#planner", "pomdp");
    await page.selectOption("#object", "box2");
    await page.fill("#seed", "5");
    await page.click("#start");
    await page.waitForSelector("#solver-panel:not([hidden]) #solver-chart canvas", { timeout: 30000 });
    const pomdpResult = await page.waitForSelector("#result[data-recognized]", { timeout: 60000 });
    assert.equal(await pomdpResult.getAttribute("data-truth"), "box2");
    const chart = await page.$eval("#solver-chart", (el) => ({
      points: Number(el.dataset.points),
      lower: Number(el.dataset.lower),
      upper: Number(el.dataset.upper),
    }));
    assert.ok(chart.points >= 3, `the bounds were drawn as they came (${chart.points} points)`);
    assert.ok(chart.lower <= chart.upper, `lower ${chart.lower} <= upper ${chart.upper}`);
    await page.screenshot({ path: path.join(outDir, "pomdp-solve.png"), fullPage: true });

    // The experiments run from the dashboard too, and their findings are drawn.
    // mallet-lift with the hand-made baseline, which stores that model for the ATG panel below (the
    // learned default's plans are the report's and the CLI tests').
    await page.selectOption("#exp-name", "mallet-lift");
    await page.fill("#exp-seed", "1");
    await page.fill("#exp-model", "mallet-handmade");
    await page.click("#exp-run");
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED]", { timeout: 60000 });
    assert.match(await page.textContent("#exp-result"), /in-reach: GRASP-red → LIFT — lifted ✓/);
    assert.match(await page.textContent("#exp-result"), /GRASP-wood → PULL → GRASP-red → LIFT/);
    // Each plan on the model's ATG, in red (Figs. 3.4, 3.5): three transitions before LIFT out of reach.
    await page.waitForSelector("#exp-result figure.exp-plan-atg[data-presentation=handle-out-of-reach] svg.atg");
    assert.equal(await page.locator("#exp-result figure.exp-plan-atg[data-presentation=handle-out-of-reach] .atg-edge.taken").count(), 3);
    assert.equal(await page.locator("#exp-result figure.exp-plan-atg[data-presentation=in-reach] .atg-edge.taken").count(), 1);
    await page.selectOption("#exp-name", "searchtrack");
    await page.fill("#exp-model", "");
    await page.click("#exp-run");
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED] svg.heatmap", { timeout: 60000 });
    assert.match(await page.textContent("#exp-result"), /\[X X\]/);
    await page.screenshot({ path: path.join(outDir, "experiments.png"), fullPage: true });
    await page.selectOption("#exp-name", "visual-recognition");
    await page.fill("#exp-trials", "4");
    await page.click("#exp-run");
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED] .exp-visual-recognition", { timeout: 120000 });
    for (const condition of ["visual", "manual"]) {
      // Two matrices per condition: thresholded, then the most probable object.
      const tables = page.locator(`#exp-result [data-condition=${condition}] table.confusion`);
      assert.equal(await tables.count(), 2, `${condition}: two confusion matrices`);
      for (const k of [0, 1])
        assert.equal(await tables.nth(k).locator("tbody tr").count(), 4, `${condition}: one row per object`);
    }
    // Beside the thresholded score, the most probable object (Table 3.1's inference), per condition.
    assert.equal(await page.locator("#exp-result .exp-most-probable").count(), 2);
    await page.screenshot({ path: path.join(outDir, "visual-recognition.png"), fullPage: true });
    // grasp-and-place with the learned default: in reach it grasps the handle and places the mallet.
    await page.selectOption("#exp-name", "grasp-and-place");
    await page.fill("#exp-trials", "2");
    await page.click("#exp-run");
    await page.waitForSelector("#exp-result[data-status=SUCCEEDED] .exp-runs", { timeout: 60000 });
    assert.match(await page.textContent("#exp-result"), /in-reach: GRASP-red → PLACE — placed ✓/);
    assert.equal(await page.locator("#exp-result li[data-presentation=handle-out-of-reach]").count(), 1);

    // The ATG of a stored model, drawn: the hand-made mallet's, stored by mallet-lift.
    await showAtgOf(page, "mallet-handmade");
    assert.equal(await page.locator("#atg svg .atg-node").count(), 6, "the hand-made mallet's six aspects");
    assert.ok((await page.locator("#atg svg .atg-edge").count()) >= 5, "and its transitions");
    // The probability cut: at P >= 0.9 only the likelier transitions stay.
    const allEdges = await page.locator("#atg svg .atg-edge").count();
    await page.fill("#atg-min", "90");
    await page.dispatchEvent("#atg-min", "change");
    await page.waitForFunction(() => /with P ≥ 0\.90/.test(document.getElementById("atg-info")?.textContent ?? ""));
    const likelyEdges = await page.locator("#atg svg .atg-edge").count();
    assert.ok(likelyEdges > 0 && likelyEdges < allEdges, `${likelyEdges} of ${allEdges} transitions at P >= 0.9`);
    for (const label of await page.locator("#atg svg .atg-edge text").allTextContents())
      assert.ok(Number(label.split(" ").pop()) >= 0.9, label);
    await page.screenshot({ path: path.join(outDir, "atg.png"), fullPage: true });
    // The latest report, rendered in its panel, its plots loaded from /report/.
    await page.click("#report-details summary");
    await page.waitForSelector("#report[data-loaded=true]", { timeout: 10000 });
    assert.match(await page.textContent("#report"), /Figs\. 4\.6 and 4\.7/);
    await page.waitForFunction(() => {
      const img = document.querySelector("#report img[src='/report/figs-4.6-4.7-plans.svg']");
      return img instanceof HTMLImageElement && img.complete && img.naturalWidth > 0;
    }, null, { timeout: 10000 });
    await page.screenshot({ path: path.join(outDir, "report.png"), fullPage: true });
    assert.deepEqual(errors, [], "no script errors in the page");
  } finally {
    await browser.close();
    server.kill("SIGTERM");
    await new Promise((r) => server.once("exit", r));
    rmSync(dir, { recursive: true, force: true });
  }
});
