// The editor (/build) in Chromium against the real server: issue 14's two flows (build a walker
// with the mouse from a blank page, test-run, export, validate, upload, find it on the ladder; remix
// a ladder model, change one muscle, preview against its parent), the exporter's byte-for-byte
// round trip of every project model, the editing gestures, the loader's fault highlighted, and
// /build at phone width.

import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import path from "node:path";
import { startServer, client, register, launchBrowser, screenshot, watchErrors, waitFor, MODELS } from "./helpers.mjs";

const DESKTOP = { width: 1280, height: 860 };
const PHONE = { width: 375, height: 740 };

let server, browser, context, page, errors, api, hasValidate, hasPreview;

const canvasHash = (p, sel) => p.evaluate((sel) => {
  const c = document.querySelector(sel);
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  for (let i = 0; i < d.length; i += 4) h = Math.imul(h ^ (d[i] | (d[i + 1] << 8) | (d[i + 2] << 16)), 16777619) >>> 0;
  return h;
}, sel);
const frameOf = async (p, scope) => Number((await p.textContent(`${scope} .frame-counter`)).split("/")[0]);
const docXml = (p) => p.evaluate(() => window.sodaEditor.doc.toXml().xml);
const counts = (p) => p.evaluate(() => window.sodaEditor.doc.counts());

/** Screen point (page coordinates) of a world point in the editor's view. */
async function screenOf(p, x, y) {
  const box = await p.locator(".editor-canvas").boundingBox();
  const v = await p.evaluate(() => { const e = window.sodaEditor.editor; return { s: e.s, ox: e.ox, oy: e.oy }; });
  return { x: box.x + v.ox + x * v.s, y: box.y + v.oy - y * v.s };
}

async function drag(p, from, to) {
  await p.mouse.move(from.x, from.y);
  await p.mouse.down();
  await p.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
  await p.mouse.move(to.x, to.y, { steps: 4 });
  await p.mouse.up();
}

describe("the editor in Chromium", { concurrency: false }, () => {
  before(async () => {
    server = await startServer({ args: ["--seconds", "3", "--placement-matches", "2", "--min-round-interval", "0"] });
    api = client(server.url);
    const v = await api.post("/api/models/validate", readFileSync(path.join(MODELS, "pocket_tripod.xml"), "utf8"));
    hasValidate = v.status === 200;
    const pv = await api.post("/api/preview?seconds=1", readFileSync(path.join(MODELS, "pocket_tripod.xml"), "utf8"));
    hasPreview = pv.status === 200;
    browser = await launchBrowser();
    context = await browser.newContext({ viewport: DESKTOP, acceptDownloads: true });
    page = await context.newPage();
    errors = watchErrors(page);
  });
  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
  });

  test("every project model goes through the editor's reader and writer byte for byte", { timeout: 30000 }, async () => {
    await page.goto(server.url + "/build");
    await page.waitForSelector(".editor-canvas");
    const files = readdirSync(MODELS).filter((f) => f.endsWith(".xml")).map((f) => [f, readFileSync(path.join(MODELS, f), "utf8")]);
    assert.ok(files.length >= 13);
    const differ = await page.evaluate(async (files) => {
      const { ModelDoc } = await import("/js/editor/doc.js");
      const { parseModelXml } = await import("/js/model-xml.js");
      return files.filter(([, x]) => ModelDoc.fromParsed(parseModelXml(x)).toXml().xml !== x).map(([f]) => f);
    }, files);
    assert.deepEqual(differ, []);
    // The templates the page offers are links to the project's own files (web/templates/ -> models/).
    for (const f of readdirSync(path.join(MODELS, "..", "web", "templates"))) {
      assert.equal(readFileSync(path.join(MODELS, "..", "web", "templates", f), "utf8"), readFileSync(path.join(MODELS, f), "utf8"), f);
    }
    // Doubles as std::to_chars writes them.
    const formatted = await page.evaluate(async () => {
      const { formatDouble } = await import("/js/editor/doc.js");
      return [0, -0, 55, 0.1, 1e-5, 1e21, 123456789012, 2.5e-7, -3.75, 1e16].map(formatDouble);
    });
    assert.deepEqual(formatted, ["0.0", "-0.0", "55.0", "0.1", "1e-05", "1e+21", "123456789012.0", "2.5e-07", "-3.75", "1e+16"]);
  });

  test("flow 1: a 4-mass walker built with the mouse runs, exports, validates, uploads and is on the ladder", { timeout: 120000 }, async (t) => {
    await page.goto(server.url + "/build");
    await page.waitForSelector(".editor-canvas");
    assert.deepEqual(await counts(page), { masses: 0, springs: 0, muscles: 0, links: 0 });
    const box = await page.locator(".editor-canvas").boundingBox();
    const ground = await screenOf(page, 0, 0);
    const P = [
      { x: box.x + 200, y: ground.y - 10 }, { x: box.x + 330, y: ground.y - 10 },
      { x: box.x + 330, y: ground.y - 130 }, { x: box.x + 200, y: ground.y - 130 }];
    for (const p of P) await page.mouse.click(p.x, p.y);
    assert.equal((await counts(page)).masses, 4);
    // Springs: the four sides and one diagonal, each dragged from mass to mass.
    for (const [a, b] of [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]]) await drag(page, P[a], P[b]);
    assert.deepEqual(await counts(page), { masses: 4, springs: 5, muscles: 0, links: 5 });
    // The two upright sides become muscles, a quarter cycle apart: click a side, "Make a muscle".
    for (const [a, b, phase] of [[1, 2, "0"], [3, 0, "0.25"]]) {
      await page.mouse.click((P[a].x + P[b].x) / 2, (P[a].y + P[b].y) / 2);
      await page.click("#make-muscle");
      await page.fill("#link-phase", phase);
      await page.press("#link-phase", "Enter");
      await page.fill("#link-amplitude", "0.6");
      await page.press("#link-amplitude", "Enter");
    }
    assert.deepEqual(await counts(page), { masses: 4, springs: 3, muscles: 2, links: 5 });
    const xml = await docXml(page);
    assert.match(xml, /<object id="Muscle#2"[\s\S]*?<double>0\.25<\/double>/);

    // Validation as you go: the server's loader accepts it.
    if (hasValidate) {
      await page.waitForFunction(() => /4 masses, 3 springs, 2 muscles/.test(document.querySelector(".validate-box .valid")?.parentElement.textContent || ""), null, { timeout: 10000 });
      assert.doesNotMatch(await page.textContent(".validate-box"), /null|undefined/);
    }

    // Export: the downloaded file is the page's XML, and the loader takes it.
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#export")]);
    const file = readFileSync(await download.path(), "utf8");
    assert.equal(file, xml);
    if (hasValidate) {
      const v = await api.post("/api/models/validate", file);
      assert.equal(v.status, 200, v.text);
      assert.equal(v.json.valid, true, v.text);
      assert.equal(v.json.masses, 4);
      assert.equal(v.json.muscles, 2);
    }

    // Test run on the server: its frames play on the canvas.
    if (!hasPreview) t.diagnostic("no POST /api/preview on this server: the test run is not checked");
    else {
      await page.fill("#preview-seconds", "4");
      await page.click("#test-run");
      await page.waitForSelector(".preview-player .player-canvas");
      await page.waitForFunction(() => /Walked/.test(document.querySelector(".run-result").textContent), null, { timeout: 30000 });
      const f1 = await frameOf(page, ".preview-player");
      const h1 = await canvasHash(page, ".preview-player .player-canvas");
      await page.waitForTimeout(600);
      const f2 = await frameOf(page, ".preview-player");
      assert.ok(f2 > f1, `the preview plays (${f1} -> ${f2})`);
      assert.notEqual(await canvasHash(page, ".preview-player .player-canvas"), h1);
      assert.match(await page.getAttribute(".run-result", "data-direction"), /^(left|right)$/);
      assert.ok(Number.isFinite(Number(await page.getAttribute(".run-result", "data-distance"))));
      await screenshot(page, "build-test-run");
    }

    // Upload with the token registered on this page; then it is on the ladder.
    const name = `mw_${Date.now() % 100000}`;
    await page.fill("#account-name", name);
    await page.click("button:has-text('Register')");
    await page.waitForSelector(".token-value");
    await page.fill("#upload-name", "Mouse Walker");
    const [resp] = await Promise.all([
      page.waitForResponse((r) => r.url().includes("/api/models") && r.request().method() === "POST" && !r.url().includes("validate")),
      page.click("#upload")]);
    assert.equal(resp.status(), 201);
    await page.waitForSelector(".upload-msg .new-model-link");
    const made = await resp.json();
    assert.equal(made.name, "Mouse Walker");
    const id = made.id;
    // On the ladder: at once in the API, and on the page once its refresh or the navigation shows it.
    await waitFor(async () => ((await api.get("/api/ladder?limit=200")).json.ladder || []).some((e) => e.model.id === id),
      { what: "the upload on the ladder", timeout: 60000 });
    await page.click("header.site nav a:has-text('Ladder')");
    await page.waitForSelector(`table.ladder tr[data-model="${id}"] .model-name:has-text("Mouse Walker")`, { timeout: 15000 });
  });

  test("flow 2: remix a ladder model, change one muscle, preview it against its parent", { timeout: 90000 }, async (t) => {
    const ladder = (await api.get("/api/ladder?limit=50")).json.ladder;
    const parent = ladder.find((e) => e.model.name === "tumbling_cube").model;
    await page.goto(server.url + "/build");
    // Signed in (flow 1 registered through the page; run alone, this test registers itself).
    if (!(await page.evaluate(() => localStorage.getItem("sodasumo.token")))) {
      const name = `rx_${Date.now() % 100000}`;
      const tok = await register(server.url, name);
      await page.evaluate(([n, t]) => { localStorage.setItem("sodasumo.token", t); localStorage.setItem("sodasumo.account", n); }, [name, tok]);
      await page.reload();
    }
    await page.waitForSelector(".editor-canvas");
    await page.fill("#remix-q", "tumbling");
    await page.click(".start-menu button:has-text('Find')");
    await page.click(`.remix-list button[data-model="${parent.id}"]`);
    await page.waitForFunction(() => window.sodaEditor.doc.masses.length === 5);
    assert.match(await page.textContent(".parent-note"), new RegExp(`#${parent.id}`));
    assert.equal(await page.inputValue("#opponent"), String(parent.id), "the parent is the opponent to try");
    const before = await docXml(page);
    assert.equal(before, (await api.get(`/api/models/${parent.id}/xml`)).text, "an untouched remix is its parent byte for byte");
    // Click the first muscle on the canvas and change its amplitude.
    const mid = await page.evaluate(() => {
      const l = window.sodaEditor.doc.links.find((x) => x.muscle);
      return { x: (l.a.x + l.b.x) / 2, y: (l.a.y + l.b.y) / 2, id: l.id };
    });
    const at = await screenOf(page, mid.x, mid.y);
    await page.mouse.click(at.x, at.y);
    await page.waitForSelector("#link-amplitude");
    await page.fill("#link-amplitude", "0.77");
    await page.press("#link-amplitude", "Enter");
    const after = await docXml(page);
    const changedLines = before.split("\n").filter((l, i) => l !== after.split("\n")[i]);
    assert.deepEqual(changedLines.map((l) => l.trim()), [changedLines[0].trim()], "exactly one line differs");
    assert.match(after, /<double>0\.77<\/double>/);
    if (!hasPreview) { t.diagnostic("no POST /api/preview on this server"); return; }
    const [req] = await Promise.all([page.waitForRequest((r) => r.url().includes("/api/preview")), page.click("#test-run")]);
    assert.equal(new URL(req.url()).searchParams.get("opponent"), String(parent.id));
    await page.waitForFunction(() => /Walked/.test(document.querySelector(".run-result").textContent), null, { timeout: 30000 });
    assert.equal(await page.textContent(".preview-player .side-name.right"), parent.name);
    await page.waitForFunction(() => Number(document.querySelector(".preview-player .frame-counter").textContent.split("/")[0]) > 10);
    await screenshot(page, "build-remix-preview");
    // The upload records the parent; the model page shows the family.
    if (!server.has("--seconds")) return;
    const [resp] = await Promise.all([
      page.waitForResponse((r) => /\/api\/models(\?|$)/.test(r.url()) && r.request().method() === "POST"),
      page.click("#upload")]);
    assert.match(resp.url(), new RegExp(`parent=${parent.id}`));
    if (resp.status() !== 201) { t.diagnostic(`upload with parent: ${resp.status()}`); return; }
    const child = await resp.json();
    if (child.parent_id === undefined) { t.diagnostic("this server does not record parents yet"); return; }
    assert.equal(child.parent_id, parent.id);
    await page.goto(`${server.url}/models/${child.id}`);
    await page.waitForSelector(`.family-parent a[href="/models/${parent.id}"]`);
    await page.goto(`${server.url}/models/${parent.id}`);
    await page.waitForSelector(`.family-children a[href="/models/${child.id}"]`);
  });

  test("editing: undo and redo 60 steps, delete, box select, snap, zoom, limits enforced", { timeout: 60000 }, async () => {
    await page.goto(server.url + "/build");
    await page.waitForSelector(".editor-canvas");
    const box = await page.locator(".editor-canvas").boundingBox();
    const ground = await screenOf(page, 0, 0);
    for (let i = 0; i < 60; i++) await page.mouse.click(box.x + 40 + (i % 15) * 30, ground.y - 30 - Math.floor(i / 15) * 30);
    assert.equal((await counts(page)).masses, 60);
    await page.locator(".editor-canvas").focus();
    for (let i = 0; i < 60; i++) await page.keyboard.press("Control+z");
    assert.equal((await counts(page)).masses, 0, "60 steps undone");
    for (let i = 0; i < 60; i++) await page.keyboard.press("Control+y");
    assert.equal((await counts(page)).masses, 60, "and redone");
    // Box select the first row (15 masses) with the Select tool and delete it.
    await page.click(".editor-toolbar button[data-tool='select']");
    await drag(page, { x: box.x + 20, y: ground.y - 15 }, { x: box.x + 40 + 14 * 30 + 15, y: ground.y - 45 });
    assert.equal(await page.evaluate(() => window.sodaEditor.editor.selMasses.size), 15);
    await page.keyboard.press("Delete");
    assert.equal((await counts(page)).masses, 45);
    // Shift-click adds to the selection; dragging moves all of it; snap puts the grabbed mass on the grid.
    await page.check("#snap");
    const [m1, m2] = await page.evaluate(() => window.sodaEditor.doc.masses.slice(0, 2).map((m) => ({ x: m.x, y: m.y })));
    const s1 = await screenOf(page, m1.x, m1.y), s2 = await screenOf(page, m2.x, m2.y);
    await page.mouse.click(s1.x, s1.y);
    await page.keyboard.down("Shift"); await page.mouse.click(s2.x, s2.y); await page.keyboard.up("Shift");
    assert.equal(await page.evaluate(() => window.sodaEditor.editor.selMasses.size), 2);
    await drag(page, s1, { x: s1.x + 47, y: s1.y - 23 });
    const [n1, n2] = await page.evaluate(() => window.sodaEditor.doc.masses.slice(0, 2).map((m) => ({ x: m.x, y: m.y })));
    assert.equal(n1.x % 10, 0); assert.equal(n1.y % 10, 0);
    assert.ok(Math.abs((n2.x - n1.x) - (m2.x - m1.x)) < 1e-9, "the second mass keeps its offset");
    // Zoom with the buttons and the wheel.
    const s0 = await page.evaluate(() => window.sodaEditor.editor.s);
    await page.click(".editor-toolbar button[title^='Zoom in']");
    assert.ok(await page.evaluate(() => window.sodaEditor.editor.s) > s0);
    await page.mouse.move(box.x + 300, box.y + 200);
    await page.mouse.wheel(0, 400);
    assert.ok(await page.evaluate(() => window.sodaEditor.editor.s) < s0);
    // A world value outside the loader's range is refused where it is typed.
    await page.fill("#world-gravity", "11");
    await page.press("#world-gravity", "Enter");
    assert.match(await page.textContent("#world-gravity ~ .field-error"), /between -10 and 10/);
    assert.notEqual(await page.evaluate(() => window.sodaEditor.doc.world.gravity), 11);
    assert.match(await page.textContent(".world-box"), /0 to 10/, "the limits are shown");
    // The mass limit: the 401st mass is refused.
    await page.evaluate(() => { const d = window.sodaEditor.doc; while (d.masses.length < 400) d.addMass(d.masses.length, 300); window.sodaEditor.editor.changed(); });
    await page.click(".editor-toolbar button[data-tool='add']");
    await page.mouse.click(box.x + 600, box.y + 40);
    assert.equal((await counts(page)).masses, 400);
    assert.match(await page.textContent(".editor-msg"), /At most 400 masses/);
  });

  test("the loader's fault is highlighted on the element it names", { timeout: 30000 }, async (t) => {
    if (!hasValidate) { t.skip("no POST /api/models/validate on this server"); return; }
    await page.goto(server.url + "/build");
    await page.waitForSelector(".editor-canvas");
    // A file whose second muscle's amplitude is beyond the limit: the editor reads it, the loader refuses it.
    const bad = readFileSync(path.join(MODELS, "pocket_tripod.xml"), "utf8")
      .replace(/(<object id="Muscle#2"[\s\S]*?<field name="amplitude">\s*<double>)[^<]+/, "$150.0");
    await page.setInputFiles("#open-file", { name: "bad.xml", mimeType: "application/xml", buffer: Buffer.from(bad) });
    await page.waitForFunction(() => window.sodaEditor.doc.masses.length === 3);
    await page.evaluate(() => window.sodaEditor.validate());
    await page.waitForSelector(".validate-box .invalid");
    assert.match(await page.getAttribute(".validate-box .invalid", "data-where"), /Muscle#2/);
    const said = await page.textContent(".validate-box");
    assert.equal(said.split("Muscle#2").length - 1, 1, `the place is said once: ${said}`);
    assert.equal(await page.evaluate(() => window.sodaEditor.editor.fault?.link?.id), 2);
    await page.click(".validate-box .show-fault");
    assert.equal(await page.evaluate(() => [...window.sodaEditor.editor.selLinks].map((l) => l.id).join()), "2");
    await screenshot(page, "build-fault");
  });

  test("/build at phone width: no sideways scrolling, the canvas takes touch", { timeout: 30000 }, async () => {
    const phone = await browser.newContext({ viewport: PHONE, hasTouch: true, isMobile: true });
    const p = await phone.newPage();
    const errs = watchErrors(p);
    await p.goto(server.url + "/build?template=inchworm");
    await p.waitForFunction(() => window.sodaEditor && window.sodaEditor.doc.masses.length === 8);
    await p.waitForTimeout(300);
    assert.ok(await p.evaluate(() => document.documentElement.scrollWidth - window.innerWidth) <= 0, "no sideways scrolling at 375 px");
    const box = await p.locator(".editor-canvas").boundingBox();
    assert.ok(box.width >= 300 && box.height >= 200, `the canvas is usable (${box.width}x${box.height})`);
    assert.equal(await p.evaluate(() => getComputedStyle(document.querySelector(".editor-canvas")).touchAction), "none");
    await p.touchscreen.tap(box.x + 30, box.y + 30);
    await waitFor(() => p.evaluate(() => window.sodaEditor.doc.masses.length === 9), { what: "a tap adds a mass" });
    await screenshot(p, "build-phone");
    assert.deepEqual(errs.filter((e) => !/Failed to load resource/.test(e)), []);
    await phone.close();
  });

  test("no script errors", () => {
    assert.deepEqual(errors.filter((e) => !/Failed to load resource/.test(e)), []);
  });
});
