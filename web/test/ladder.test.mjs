// The ladder's transparency in Chromium against the real server: a small ladder of five of the
// project's creatures plays every pairing once and goes idle; the ladder page then shows the
// progress, ratings ± uncertainty and a head-to-head heat map with one square per pair, and a
// model page lists every one of its facts and draws its rating history with the uncertainty band.
// Skips itself against a server without GET /api/ladder/matrix (before issue 13).

import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdtempSync, copyFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { startServer, client, waitFor, launchBrowser, screenshot, watchErrors, MODELS } from "./helpers.mjs";

const PHONE = { width: 375, height: 740 };
const DESKTOP = { width: 1280, height: 860 };
// The five smallest project creatures: ten pairings of 3 s bouts finish in seconds.
const FIVE = ["pocket_tripod.xml", "tumbling_cube.xml", "inchworm.xml", "stilt_strider.xml", "belly_bumper.xml"];

let server, browser, page, errors, api, seedDir, supported = false;
const overflowX = (p) => p.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);

describe("ladder transparency in Chromium", { concurrency: false }, () => {
  before(async () => {
    seedDir = mkdtempSync(path.join(tmpdir(), "sodasumo-five-"));
    for (const f of FIVE) copyFileSync(path.join(MODELS, f), path.join(seedDir, f));
    server = await startServer({ args: ["--seed-models", seedDir, "--seconds", "3", "--placement-matches", "2", "--min-round-interval", "0"] });
    api = client(server.url);
    supported = (await api.get("/api/ladder/matrix?top=2")).status !== 404;
    browser = await launchBrowser();
    const context = await browser.newContext({ viewport: DESKTOP });
    page = await context.newPage();
    errors = watchErrors(page);
  });
  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
    if (seedDir) rmSync(seedDir, { recursive: true, force: true });
  });

  test("the ladder completes, goes idle, and shows its progress and head-to-head matrix", { timeout: 240000 }, async (t) => {
    if (!supported) { t.skip("this server has no /api/ladder/matrix"); return; }
    const progress = await waitFor(async () => {
      const p = (await api.get("/api/ladder/progress")).json;
      return p.pairings_possible === 10 && p.pairings_played === 10 && p.pairings_wanted === 0 && p.state === "idle" ? p : null;
    }, { timeout: 200000, interval: 500, what: "all 10 pairings played and the ladder idle" });
    assert.equal(progress.active_models, 5);
    const ladder = (await api.get("/api/ladder")).json;
    const matrix = (await api.get("/api/ladder/matrix?top=16")).json;
    assert.equal(matrix.models.length, 5);
    await page.goto(server.url + "/");
    await page.waitForSelector("table.ladder tbody tr[data-model]");
    await page.waitForSelector(".h2h g.cell");
    // One square per (row, column) pair; the played ones coloured as the API says.
    assert.equal(await page.locator(".h2h g.cell").count(), 25);
    assert.equal(await page.locator(".h2h g.cell.self").count(), 5);
    let played = 0;
    for (let i = 0; i < 5; i++) {
      for (let j = 0; j < 5; j++) {
        const c = matrix.cells[i][j];
        if (i === j) { assert.equal(c, null); continue; }
        assert.ok(c, `pair ${i},${j} is played`);
        played++;
        const kind = c.outcome > 0.75 ? "win" : c.outcome < 0.25 ? "loss" : "draw";
        const cell = page.locator(`.h2h g.cell[data-row="${i}"][data-col="${j}"]`);
        assert.match(await cell.getAttribute("class"), new RegExp(`\\b${kind}\\b`));
        const title = await cell.locator("title").textContent();
        assert.ok(title.includes(`${c.points} points`) && title.includes(`expected ${c.expected.toFixed(2)}`), title);
      }
    }
    assert.equal(played, 20);
    // The same, for screen readers: a (visually hidden) table with a row per model.
    assert.equal(await page.locator(".h2h-figure table tbody tr").count(), 5);
    assert.match(await page.textContent(".ladder-progress"), /all 10 pairings played · none wanted/);
    assert.match(await page.textContent(".ladder-progress .state"), /idle/);
    // Rating ± uncertainty in every row, as the API has them.
    const rows = await page.$$eval("table.ladder tbody tr[data-model] td.rating", (tds) => tds.map((td) => td.textContent));
    assert.equal(rows.length, 5);
    ladder.ladder.forEach((e, i) => assert.equal(rows[i], `${Math.round(e.rating)} ±${Math.round(e.uncertainty)}`));
    assert.doesNotMatch(await page.textContent("main"), /null|undefined|NaN/);
    await screenshot(page, "ladder-matrix-desktop");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(300);
    assert.ok(await overflowX(page) <= 0, "no sideways scrolling at 375 px");
    assert.equal(await page.locator(".h2h g.cell").count(), 25);
    await screenshot(page, "ladder-matrix-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("a model page lists every fact, its best wins and worst losses, and the rating history with its band", { timeout: 60000 }, async (t) => {
    if (!supported) { t.skip("this server has no /api/ladder/matrix"); return; }
    const ladder = (await api.get("/api/ladder")).json.ladder;
    // The model with the most wins and losses between them shows both lists.
    const pick = ladder.slice().sort((a, b) => Math.min(b.wins, b.losses) - Math.min(a.wins, a.losses))[0];
    const id = pick.model.id;
    const facts = (await api.get(`/api/models/${id}/facts`)).json;
    assert.equal(facts.facts.length, 4, "one fact per opponent");
    await page.goto(`${server.url}/models/${id}`);
    await page.waitForSelector("table.facts-table tbody tr");
    const matches = await page.$$eval("table.facts-table tbody tr", (trs) => trs.map((tr) => Number(tr.dataset.match)));
    assert.deepEqual(matches, facts.facts.map((f) => f.match));
    // Each row: the opponent, both legs' scores (left, then right), the points, outcome, expected and surprise.
    for (const f of facts.facts) {
      const cells = await page.$$eval(`table.facts-table tr[data-match="${f.match}"] td`, (tds) => tds.map((td) => td.textContent.trim()));
      assert.ok(cells[0].startsWith(f.opponent.name), cells[0]);
      const leg = (side) => { const l = f.legs.find((x) => x.side === side); return l.score > 0 ? `+${l.score}` : String(l.score); };
      assert.equal(cells[1], `${leg("left")} ${leg("right")}`);
      assert.equal(cells[2], String(f.points));
      assert.equal(cells[3], f.outcome);
      assert.equal(cells[4], f.expected.toFixed(2));
      assert.equal(cells[5].replace("−", "-").replace("±", "+"), `${f.surprise >= -0.005 ? "+" : "-"}${Math.abs(f.surprise).toFixed(2)}`);
    }
    assert.equal(await page.locator(".bw.best li").count(), facts.best_wins.length);
    assert.equal(await page.locator(".bw.worst li").count(), facts.worst_losses.length);
    // The history: a line through every point, a dot each, and the band around it.
    await page.waitForSelector("svg.rating-chart polygon.band");
    const line = await page.getAttribute("svg.rating-chart polyline.line", "points");
    assert.equal(line.trim().split(/\s+/).length, facts.history.length);
    assert.equal(await page.locator("svg.rating-chart circle.dot").count(), facts.history.length);
    const band = await page.getAttribute("svg.rating-chart polygon.band", "points");
    assert.equal(band.trim().split(/\s+/).length, 2 * facts.history.length, "the band has an upper and a lower edge");
    assert.doesNotMatch(await page.textContent("main"), /null|undefined|NaN/);
    await screenshot(page, "model-facts-desktop");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(300);
    assert.ok(await overflowX(page) <= 0, "no sideways scrolling at 375 px");
    await screenshot(page, "model-facts-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("no script errors", (t) => {
    if (!supported) { t.skip("this server has no /api/ladder/matrix"); return; }
    assert.deepEqual(errors.filter((e) => !/Failed to load resource/.test(e)), []);
  });
});
