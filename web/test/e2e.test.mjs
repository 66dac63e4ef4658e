// End-to-end: the real server (a temp database, the project's models seeded, short bouts) and the
// web client in headless Chromium. Screenshots go to build/web-screenshots/ ($WEB_SCREENSHOTS).

import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { startServer, client, register, variant, waitFor, launchBrowser, screenshot, watchErrors } from "./helpers.mjs";

const PHONE = { width: 375, height: 740 };
const DESKTOP = { width: 1280, height: 860 };

let server, browser, context, page, errors, api, token, accountName;

/** A cheap hash of the player's canvas pixels. */
const canvasHash = (p) => p.evaluate(() => {
  const c = document.querySelector(".player-canvas");
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  for (let i = 0; i < d.length; i += 4) h = Math.imul(h ^ (d[i] | (d[i + 1] << 8) | (d[i + 2] << 16)), 16777619) >>> 0;
  return h;
});
const frameOf = async (p) => Number((await p.textContent(".frame-counter")).split("/")[0]);
const overflowX = (p) => p.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);

async function doneBout(pred = () => true) {
  return waitFor(async () => {
    const r = await api.get("/api/bouts?limit=200");
    return r.json.bouts.find((b) => b.status === "done" && pred(b));
  }, { what: "a finished bout", timeout: 60000 });
}

describe("web client in Chromium", { concurrency: false }, () => {
  before(async () => {
    server = await startServer({ args: ["--seconds", "3", "--placement-matches", "2", "--min-round-interval", "0"] });
    api = client(server.url);
    browser = await launchBrowser();
    context = await browser.newContext({ viewport: DESKTOP });
    page = await context.newPage();
    errors = watchErrors(page);
  });
  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
  });

  test("the ladder lists the seeded models with their drawings, at desktop and phone width", { timeout: 60000 }, async () => {
    await page.goto(server.url + "/");
    await page.waitForSelector("table.ladder tbody tr[data-model]");
    const rows = await page.$$("table.ladder tbody tr[data-model]");
    assert.equal(rows.length, 13);
    await page.waitForFunction(() => document.querySelectorAll("img.thumb.ready").length >= 8);
    const first = await page.textContent("table.ladder tbody tr:first-child .model-name");
    const ladder = (await api.get("/api/ladder?limit=1")).json.ladder[0];
    assert.equal(first, ladder.model.name);
    await screenshot(page, "ladder-desktop");
    // A result or an upload changes the ladder's generation: the open page picks it up by itself.
    const other = client(server.url, await register(server.url, `probe_${Date.now() % 100000}`));
    const up = await other.post("/api/models", variant("tumbling_cube.xml", 7, "Refresh Probe"));
    assert.equal(up.status, 201, up.text);
    await page.waitForSelector("table.ladder .model-name:has-text('Refresh Probe')", { timeout: 15000 });
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(300);
    assert.ok(await overflowX(page) <= 0, "no sideways scrolling at 375 px");
    await screenshot(page, "ladder-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("upload: register, upload a file, watch its placement matches, find it on the ladder", { timeout: 120000 }, async () => {
    accountName = `e2e_${Date.now() % 100000}`;
    await page.goto(server.url + "/upload");
    await page.fill("#account-name", accountName);
    await page.click("button:has-text('Register')");
    await page.waitForSelector(`.account-name:has-text('${accountName}')`);
    token = await page.evaluate(() => localStorage.getItem("sodasumo.token"));
    assert.match(token, /^sst_[0-9a-f]{64}$/);
    await page.setInputFiles("#model-file", { name: "walker.xml", mimeType: "application/xml",
      buffer: Buffer.from(variant("stilt_strider.xml", 1, "E2E Strider")) });
    await page.waitForSelector(".new-model-link");
    assert.equal(await page.textContent(".new-model-link"), "E2E Strider");
    // Placement bouts appear, then finish with an outcome.
    await page.waitForSelector(".placement-list li", { timeout: 30000 });
    await page.waitForSelector(".placement-list .outcome", { timeout: 60000 });
    await screenshot(page, "upload-placement");
    await page.waitForFunction(() => /Placement done/.test(document.querySelector(".placement-progress")?.textContent || ""), null, { timeout: 90000 });
    await page.click(".new-model-link");
    await page.waitForSelector(".model-canvas");
    await page.click("header.site nav a:has-text('Ladder')");
    await page.waitForSelector("table.ladder .model-name:has-text('E2E Strider')", { timeout: 15000 });
  });

  test("a bad file shows the server's located message", { timeout: 30000 }, async () => {
    const bad = variant("inchworm.xml", 2).replace(/(<object id="Spring#1"[\s\S]*?<field name="b">\s*<ref refid=")Mass#\d+/, "$1Mass#999");
    const direct = await client(server.url, token).post("/api/models", bad);
    assert.equal(direct.status, 422);
    await page.goto(server.url + "/upload");
    // Dropped on the drop zone this time (the upload test used the file input).
    const dt = await page.evaluateHandle((xml) => {
      const d = new DataTransfer();
      d.items.add(new File([xml], "broken.xml", { type: "application/xml" }));
      return d;
    }, bad);
    await page.dispatchEvent(".dropzone", "dragover", { dataTransfer: dt });
    await page.dispatchEvent(".dropzone", "drop", { dataTransfer: dt });
    await page.waitForSelector(".error-box");
    assert.equal(await page.textContent(".error-message"), direct.json.error.message);
    assert.match(direct.json.error.message, /Mass#999/);
    // The place is said once: in the message when the server put it there, else on its own line.
    const where = direct.json.error.where;
    if (where && direct.json.error.message.includes(where)) assert.equal(await page.$(".error-where"), null);
    else if (where) assert.equal(await page.textContent(".error-where code"), where);
    await screenshot(page, "upload-error");
    await page.setViewportSize(PHONE);
    assert.ok(await overflowX(page) <= 0);
    await screenshot(page, "upload-error-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("replay: the canvas changes between frames; keys seek and play; the score shows at the end", { timeout: 60000 }, async () => {
    const b = await doneBout((x) => x.result && x.result.contact && x.kind !== "challenge");
    await page.goto(`${server.url}/bouts/${b.id}?autoplay=0`);
    await page.waitForFunction(() => /^0 \//.test(document.querySelector(".frame-counter")?.textContent || ""));
    const h0 = await canvasHash(page);
    await page.keyboard.press("Shift+ArrowRight");
    await page.keyboard.press("Shift+ArrowRight");
    await page.waitForFunction(() => /^100 \//.test(document.querySelector(".frame-counter").textContent));
    await page.waitForTimeout(100);
    const h100 = await canvasHash(page);
    assert.notEqual(h0, h100, "frame 100 looks different from frame 0");
    await page.keyboard.press("ArrowLeft");
    await page.waitForFunction(() => /^99 \//.test(document.querySelector(".frame-counter").textContent));
    await page.keyboard.press("End");
    await page.waitForSelector(".player-score:not([hidden])");
    const score = await page.textContent(".player-score");
    const r = b.result;
    if (r.winner === "draw") assert.match(score, /Draw/);
    else assert.ok(score.includes((r.winner === "left" ? b.left : b.right).name) && score.includes(String(r.score)), score);
    await screenshot(page, "replay-end");
    await page.keyboard.press("Home");
    await page.keyboard.press(" ");
    await page.waitForSelector(".player-controls button[aria-label='Pause']");
    const f1 = await frameOf(page);
    await page.waitForTimeout(600);
    const f2 = await frameOf(page);
    assert.ok(f2 > f1 + 10, `playing advances (${f1} -> ${f2})`);
    await page.keyboard.press("ArrowUp");   // 2x
    assert.equal(await page.inputValue(".player-controls .speed"), "2");
    await page.keyboard.press(" ");
    await page.waitForSelector(".player-controls button[aria-label='Play']");
    await screenshot(page, "replay-desktop");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(200);
    assert.ok(await overflowX(page) <= 0);
    await screenshot(page, "replay-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("model page: drawing, rating chart, bouts, XML download and a challenge", { timeout: 60000 }, async () => {
    const ladder = (await api.get("/api/ladder?limit=3")).json.ladder;
    const m = ladder[0].model;
    await page.goto(`${server.url}/models/${m.id}`);
    await page.waitForSelector(".model-canvas");
    await page.waitForFunction(() => document.querySelector(".params")?.children.length > 3);
    const blank = await page.evaluate(() => {
      const c = document.querySelector(".model-canvas");
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let dark = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 100 && d[i + 3] > 0) dark++;
      return dark;
    });
    assert.ok(blank > 100, "the creature is drawn");
    await page.waitForSelector("svg.rating-chart polyline");
    await page.waitForSelector("table.bouts tbody tr");
    assert.doesNotMatch(await page.textContent("main"), /null|undefined|NaN/, "no placeholder leaks into the page");
    const href = await page.getAttribute("a[download]", "href");
    assert.equal(href, `/api/models/${m.id}/xml`);
    const xml = await page.evaluate((u) => fetch(u).then((r) => r.text()), href);
    assert.match(xml, /ConstructorApplication/);
    await screenshot(page, "model-desktop");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(300);
    assert.ok(await overflowX(page) <= 0);
    await screenshot(page, "model-phone");
    await page.setViewportSize(DESKTOP);
    // Challenge (signed in from the upload test): lands on the new bout's page.
    await page.waitForSelector("#challenge-opponent option", { state: "attached" });
    await page.selectOption("#challenge-opponent", String(ladder[1].model.id));
    await page.fill("#challenge-seconds", "2");
    await page.uncheck("#challenge-live");
    await page.click("button:has-text('Challenge')");
    await page.waitForURL(/\/bouts\/\d+$/);
    const id = Number(page.url().split("/").pop());
    const bout = (await api.get(`/api/bouts/${id}`)).json;
    assert.equal(bout.kind, "challenge");
    assert.equal(bout.left.id, m.id);
    assert.equal(bout.right.id, ladder[1].model.id);
    await page.waitForFunction(() => /\/ 101 /.test(document.querySelector(".frame-counter")?.textContent || ""), null, { timeout: 30000 });
  });

  test("live: a challenge posted with live: true plays in the viewer as it is broadcast", { timeout: 90000 }, async (t) => {
    const probe = await api.get("/api/bouts/1/live");
    assert.equal(probe.status, 426, 'GET /live without an upgrade answers 426');
    const ladder = (await api.get("/api/ladder?limit=2")).json.ladder;
    const r = await client(server.url, token).post("/api/bouts", { left: ladder[0].model.id, right: ladder[1].model.id, seconds: 6, live: true });
    assert.equal(r.status, 202, r.text);
    await page.goto(`${server.url}/bouts/${r.json.id}`);
    await page.waitForSelector(".live-badge:not([hidden])", { timeout: 30000 });
    await page.waitForFunction(() => (Number(document.querySelector(".frame-counter").textContent.split("/")[0]) || 0) > 5, null, { timeout: 30000 });
    const during = (await api.get(`/api/bouts/${r.json.id}`)).json;
    const f1 = await frameOf(page);
    const h1 = await canvasHash(page);
    await page.waitForTimeout(700);
    const f2 = await frameOf(page);
    const h2 = await canvasHash(page);
    assert.ok(f2 > f1, `live frames advance (${f1} -> ${f2})`);
    assert.notEqual(h1, h2);
    if (during.status === "running") {
      assert.equal(during.result, null);
      await screenshot(page, "live");
    }
    await page.waitForSelector(".player-score:not([hidden])", { timeout: 30000 });
    await page.waitForFunction(() => document.querySelector(".bout-info .result"), null, { timeout: 10000 });
    const after = (await api.get(`/api/bouts/${r.json.id}`)).json;
    assert.equal(after.status, "done");
    await screenshot(page, "live-end");
  });

  test("live: a viewer cut off by a server crash reconnects and sees the broadcast through", { timeout: 90000 }, async () => {
    const ladder = (await api.get("/api/ladder?limit=2")).json.ladder;
    const r = await client(server.url, token).post("/api/bouts", { left: ladder[0].model.id, right: ladder[1].model.id, seconds: 8, live: true });
    assert.equal(r.status, 202, r.text);
    await page.goto(`${server.url}/bouts/${r.json.id}`);
    await page.waitForSelector(".live-badge:not([hidden])", { timeout: 30000 });
    await page.waitForFunction(() => (Number(document.querySelector(".frame-counter").textContent.split("/")[0]) || 0) > 25, null, { timeout: 30000 });
    const before = await frameOf(page);
    // The restarted server plays the bout again and keeps its stored start:
    // the broadcast goes on from where it is, not from frame 0.
    await server.crashAndRestart();
    await page.waitForFunction(() => Number(document.querySelector(".player")?.dataset.reconnects || 0) > 0, null, { timeout: 10000 });
    await page.waitForFunction((f) => (Number(document.querySelector(".frame-counter").textContent.split("/")[0]) || 0) > f + 25,
      before, { timeout: 30000 });
    const shown = await page.textContent(".bout-status");
    assert.ok(shown.startsWith("Live"), `live again after the reconnection, not a replay: "${shown}"`);
    await page.waitForSelector(".player-score:not([hidden])", { timeout: 30000 });
    await page.waitForFunction(() => document.querySelector(".bout-info .result"), null, { timeout: 10000 });
    const after = (await api.get(`/api/bouts/${r.json.id}`)).json;
    assert.equal(after.status, "done");
  });

  test("TV: /api/tv plays bouts one after another", { timeout: 90000 }, async (t) => {
    const probe = await api.get("/api/tv");
    assert.equal(probe.status, 426, 'GET /api/tv without an upgrade answers 426');
    // A ladder that has played all its pairings is quiet, and the TV with it: give it a bout to show.
    const ladder = (await api.get("/api/ladder?limit=2")).json.ladder;
    const r = await client(server.url, token).post("/api/bouts", { left: ladder[0].model.id, right: ladder[1].model.id, seconds: 8, live: true });
    assert.equal(r.status, 202, r.text);
    await page.goto(`${server.url}/tv`);
    await page.waitForFunction(() => document.querySelector(".tv-title")?.textContent.includes("vs"), null, { timeout: 60000 });
    await page.waitForFunction(() => (Number(document.querySelector(".frame-counter").textContent.split("/")[0]) || 0) > 10, null, { timeout: 30000 });
    const box = await page.evaluate(() => { const r = document.querySelector(".player-stage").getBoundingClientRect(); return { w: r.width, h: r.height }; });
    assert.ok(box.w >= DESKTOP.width - 2 && box.h > DESKTOP.height * 0.6, `full screen: ${JSON.stringify(box)}`);
    await screenshot(page, "tv");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(300);
    assert.ok(await overflowX(page) <= 0);
    await screenshot(page, "tv-phone");
    await page.setViewportSize(DESKTOP);
  });

  test("leagues: the list, a league's standings, fixtures and results", { timeout: 150000 }, async (t) => {
    const probe = await api.get("/api/leagues");
    assert.equal(probe.status, 200, 'GET /api/leagues answers 200');
    const me = client(server.url, token);
    const ids = [];
    const mine = (await api.get(`/api/models?owner=${accountName}`)).json.models || [];
    ids.push(...mine.map((m) => m.id));
    for (const [i, f] of [["box_trotter.xml", 3], ["caterpillar.xml", 4], ["hoop_roller.xml", 5]].entries()) {
      const up = await me.post("/api/models", variant(f[0], f[1], `League ${["Trotter", "Crawler", "Hoop"][i]}`));
      assert.equal(up.status, 201, up.text);
      ids.push(up.json.id);
    }
    const start = new Date(Date.now() + 8000).toISOString().replace(/\.\d+Z$/, "Z");
    const created = await me.post("/api/leagues", { name: "E2E Cup", start_at: start, seconds: 2, round_interval: 6, max_entries: 8 });
    assert.equal(created.status, 201, created.text);
    const lid = created.json.id;
    for (const id of ids.slice(0, 3)) {
      const e = await me.post(`/api/leagues/${lid}/entries`, { model_id: id });
      assert.equal(e.status, 201, e.text);
    }
    await page.goto(`${server.url}/leagues`);
    await page.waitForSelector(`.league-card a:has-text('E2E Cup')`);
    await screenshot(page, "leagues-list");
    await page.click(`.league-card a:has-text('E2E Cup')`);
    await page.waitForSelector("table.standings tbody tr");
    assert.equal((await page.$$("table.standings tbody tr")).length, 3);
    // The fourth entry through the page's own form.
    await page.waitForSelector(`#entry-model option[value="${ids[3]}"]`, { state: "attached" });
    await page.selectOption("#entry-model", String(ids[3]));
    await page.click("button:has-text('Enter')");
    await page.waitForFunction(() => document.querySelectorAll("table.standings tbody tr").length === 4);
    await page.waitForSelector(".countdown");
    await screenshot(page, "league-open");
    // Once the first round has played, results and watch links show and the standings count them.
    await page.waitForSelector(".fixture a.btn", { timeout: 60000 });
    await page.waitForFunction(() => [...document.querySelectorAll("table.standings tbody tr td:nth-child(3)")]
      .some((td) => Number(td.textContent) > 0), null, { timeout: 90000 });
    await screenshot(page, "league-desktop");
    await page.setViewportSize(PHONE);
    await page.waitForTimeout(200);
    assert.ok(await overflowX(page) <= 0);
    await screenshot(page, "league-phone");
    await page.setViewportSize(DESKTOP);
    const href = await page.getAttribute(".fixture a.btn", "href");
    assert.match(href, /^\/bouts\/\d+$/);
  });

  test("an unknown address gets the app's own not-found page; /api stays JSON", { timeout: 20000 }, async () => {
    await page.goto(`${server.url}/no/such/page`);
    await page.waitForSelector("main h1:has-text('Nothing here')");
    const r = await api.get("/api/no-such-thing");
    assert.equal(r.status, 404);
    assert.ok(r.json && r.json.error, "an API 404 is the JSON error body");
  });

  test("no script errors on any page", () => {
    const real = errors.filter((e) => !/Failed to load resource/.test(e));
    assert.deepEqual(real, []);
  });
});
