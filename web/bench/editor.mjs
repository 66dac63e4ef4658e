// The editor (/build) in headless Chromium: (1) the frame rate while dragging at the model limit of
// 400 masses (and 1,160 links), against the idle display rate of the same page as the baseline;
// (2) a 10 s test run of the largest project model (and ../shared/models/car.xml when that folder
// is there, read at run time only), from the click on "Test run" to the first frame on the canvas,
// beside the bare POST /api/preview round trip from the same page.
//
//   node bench/editor.mjs [--runs 7] [--drag-ms 3000]
//
// Uses $SODASUMO_SERVER_BIN or the build dirs.

import { readFileSync, readdirSync, existsSync } from "node:fs";
import path from "node:path";
import { startServer, launchBrowser, MODELS, REPO, screenshot } from "../test/helpers.mjs";

const arg = (name, dflt) => { const i = process.argv.indexOf(`--${name}`); return i > 0 ? Number(process.argv[i + 1]) : dflt; };
const RUNS = arg("runs", 7);
const DRAG_MS = arg("drag-ms", 3000);
const SHARED = process.env.SODA_SHARED_MODELS || path.resolve(REPO, "..", "shared", "models");
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n ? (n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) : NaN; };
const p99 = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length * 0.99)] ?? NaN;

const server = await startServer({ seed: false, args: ["--no-ladder", "--placement-matches", "0", "--log-level", "error", "--previews-per-minute", "10000"] });
const browser = await launchBrowser();
try {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 860 } });
  const page = await ctx.newPage();
  await page.addInitScript(() => { window.sodaBench = { ts: [], draw: [], on: false, push() {} }; });
  await page.goto(server.url + "/build");
  await page.waitForFunction(() => window.sodaEditor);

  // (1) A 20 x 20 lattice: 400 masses, 760 sides and 400 diagonals.
  const made = await page.evaluate(() => {
    const { editor, doc } = window.sodaEditor;
    const ms = [];
    for (let j = 0; j < 20; j++) for (let i = 0; i < 20; i++) ms.push(doc.addMass(50 + i * 12, j * 12));
    for (let j = 0; j < 20; j++) for (let i = 0; i < 20; i++) {
      const m = ms[j * 20 + i];
      if (i < 19) doc.addSpring(m, ms[j * 20 + i + 1]);
      if (j < 19) doc.addSpring(m, ms[(j + 1) * 20 + i]);
      if (i < 19 && j < 19 && (i + j) % 2 === 0) doc.addSpring(m, ms[(j + 1) * 20 + i + 1]);
      if (i > 0 && j < 19 && (i + j) % 2 === 1) doc.addSpring(m, ms[(j + 1) * 20 + i - 1]);
    }
    editor.changed(); editor.fit();
    return doc.counts();
  });
  const box = await page.locator(".editor-canvas").boundingBox();
  const sample = async (what, act) => {
    await page.evaluate(() => { Object.assign(window.sodaBench, { ts: [], draw: [], on: true }); window.sodaEditor.editor.kick(); });
    await act();
    const { ts, draw } = await page.evaluate(() => { window.sodaBench.on = false; return { ts: window.sodaBench.ts, draw: window.sodaBench.draw }; });
    const iv = ts.slice(1).map((t, i) => t - ts[i]);
    const nominal = median(iv);
    return { what, hz: 1000 / nominal, late: iv.filter((d) => d > nominal * 1.5).length, intervals: iv.length, worst: Math.max(...iv), draw: median(draw), drawP99: p99(draw) };
  };
  // Drags the mass under (x, y) in a circle for DRAG_MS, one pointer move per display frame or so.
  const dragFrom = async (x, y) => {
    await page.mouse.move(x, y); await page.mouse.down();
    const t0 = Date.now();
    for (let k = 0; Date.now() - t0 < DRAG_MS; k++) await page.mouse.move(x + 60 * Math.sin(k / 10), y + 40 * Math.cos(k / 10) - 40);
    await page.mouse.up();
  };
  const at = await page.evaluate(() => { const { editor, doc } = window.sodaEditor; const m = doc.masses[210]; return { x: editor.ox + m.x * editor.s, y: editor.oy - m.y * editor.s }; });
  const results = { idle: [], one: [], all: [] };
  for (let run = 0; run < RUNS; run++) {
    results.idle.push(await sample("idle", () => page.waitForTimeout(DRAG_MS)));
    await page.click(".editor-toolbar button[data-tool='select']");
    await page.evaluate(() => window.sodaEditor.editor.clearSelection());
    results.one.push(await sample("one mass", () => dragFrom(box.x + at.x, box.y + at.y)));
    await page.evaluate(() => window.sodaEditor.editor.selectAll());
    results.all.push(await sample("all 400", () => dragFrom(box.x + at.x, box.y + at.y)));
    await page.evaluate(() => { const e = window.sodaEditor.editor; while (e.undoStep()); });   // back to the lattice
    await page.evaluate(() => { const e = window.sodaEditor.editor; e.fit(); });
  }
  await screenshot(page, "bench-editor-drag");
  console.log(`drag at ${made.masses} masses, ${made.links} links (${RUNS} runs of ${DRAG_MS} ms):`);
  for (const [k, rs] of Object.entries(results)) {
    console.log(`  ${k.padEnd(5)} rAF ${median(rs.map((r) => r.hz)).toFixed(1)} Hz, late frames ${median(rs.map((r) => r.late))} of ~${median(rs.map((r) => r.intervals))}, ` +
      `worst ${median(rs.map((r) => r.worst)).toFixed(1)} ms, draw ${median(rs.map((r) => r.draw)).toFixed(2)} ms (p99 ${median(rs.map((r) => r.drawP99)).toFixed(2)})`);
  }
  const idleHz = median(results.idle.map((r) => r.hz));
  console.log(`  ratio to idle: one mass ${(median(results.one.map((r) => r.hz)) / idleHz).toFixed(3)}, all 400 ${(median(results.all.map((r) => r.hz)) / idleHz).toFixed(3)}`);

  // (2) Test run: click -> first frame drawn, and the bare request from the same page.
  const sizes = readdirSync(MODELS).filter((f) => f.endsWith(".xml")).map((f) => ({ f, label: f, xml: readFileSync(path.join(MODELS, f), "utf8") }))
    .sort((a, b) => b.xml.length - a.xml.length);
  const cases = [sizes[0]];
  const car = path.join(SHARED, "car.xml");
  if (existsSync(car)) cases.push({ label: "car.xml (../shared)", xml: readFileSync(car, "utf8") });
  else console.log(`(no ${car}: the car is skipped)`);
  const probe = await page.evaluate(async () => (await fetch("/api/preview?seconds=1", { method: "POST", body: "<x/>" })).status);
  if (probe === 404 || probe === 405) { console.log(`no POST /api/preview on this server (${probe}): the preview timing is skipped`); }
  else {
    for (const c of cases) {
      await page.goto(server.url + "/build");
      await page.waitForFunction(() => window.sodaEditor);
      await page.setInputFiles("#open-file", { name: "m.xml", mimeType: "application/xml", buffer: Buffer.from(c.xml) });
      await page.waitForFunction(() => window.sodaEditor.doc.masses.length > 0);
      await page.fill("#preview-seconds", "10");
      const click = [], bare = [];
      for (let run = 0; run < RUNS; run++) {
        bare.push(await page.evaluate(async () => {
          const xml = window.sodaEditor.doc.toXml().xml;
          const t0 = performance.now();
          const r = await fetch("/api/preview?seconds=10", { method: "POST", body: xml, headers: { "Content-Type": "application/xml" } });
          await r.arrayBuffer();
          if (!r.ok) throw new Error(`preview ${r.status}`);
          return performance.now() - t0;
        }));
        await page.evaluate(() => { const p = document.querySelector(".preview-player .player"); if (p) delete p.dataset.firstFrameMs; });
        await page.click("#test-run");
        await page.waitForFunction(() => document.querySelector(".preview-player .player")?.dataset.firstFrameMs, null, { timeout: 60000 });
        click.push(Number(await page.getAttribute(".preview-player .player", "data-first-frame-ms")));
        await page.waitForTimeout(300);
      }
      const masses = await page.evaluate(() => window.sodaEditor.doc.counts());
      console.log(`test run, 10 s, ${c.label} (${masses.masses} masses, ${masses.links} links), ${RUNS} runs: ` +
        `click to first frame median ${median(click).toFixed(0)} ms (min ${Math.min(...click).toFixed(0)}, max ${Math.max(...click).toFixed(0)}); ` +
        `bare POST /api/preview round trip median ${median(bare).toFixed(0)} ms; the page's own share ${(median(click) - median(bare)).toFixed(0)} ms`);
    }
  }
  await ctx.close();
} finally {
  await browser.close();
  await server.stop();
}
