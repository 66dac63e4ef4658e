// Replay viewer frame rate in headless Chromium: plays a 10 s stretch of a bout between large
// models and measures, from requestAnimationFrame timestamps, how many display frames were late
// (an interval over 1.5x the median) and how many of the replay's 50 frames/s were never shown.
//
//   node bench/viewer_fps.mjs [--runs 5] [--seconds 12]
//
// Pairs: the project's two biggest models (models/), and ../shared/models/car.xml vs treader.xml
// when that folder is there (read at run time only). Uses $SODASUMO_SERVER_BIN or the build dirs.

import { readFileSync, existsSync, readdirSync } from "node:fs";
import path from "node:path";
import { startServer, client, register, waitFor, launchBrowser, MODELS, REPO, screenshot } from "../test/helpers.mjs";

const arg = (name, dflt) => { const i = process.argv.indexOf(`--${name}`); return i > 0 ? Number(process.argv[i + 1]) : dflt; };
const RUNS = arg("runs", 5);
const SECONDS = arg("seconds", 12);
const SHARED = process.env.SODA_SHARED_MODELS || path.resolve(REPO, "..", "shared", "models");

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n ? (n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) : NaN; };

function biggestProjectModels() {
  const sizes = readdirSync(MODELS).filter((f) => f.endsWith(".xml")).map((f) => {
    const xml = readFileSync(path.join(MODELS, f), "utf8");
    const count = (re) => (xml.match(re) || []).length;
    return { f, values: count(/<object id="Mass#/g), links: count(/<object id="(Spring|Muscle)#/g) };
  }).sort((a, b) => (b.values + b.links) - (a.values + a.links));
  return sizes.slice(0, 2);
}

const server = await startServer({ args: ["--no-ladder", "--placement-matches", "0", "--log-level", "error"] });
const browser = await launchBrowser();
try {
  const token = await register(server.url, "bench");
  const me = client(server.url, token);
  const upload = async (xml) => {
    const r = await me.post("/api/models", xml);
    if (r.status === 201) return r.json;
    if (r.status === 409) return (await me.get(`/api/models/${r.json.error.existing_id}`)).json;
    throw new Error(`upload: ${r.status} ${r.text}`);
  };
  const pairs = [];
  const [a, b] = biggestProjectModels();
  pairs.push({ label: `${a.f} vs ${b.f}`, left: readFileSync(path.join(MODELS, a.f), "utf8"), right: readFileSync(path.join(MODELS, b.f), "utf8") });
  const car = path.join(SHARED, "car.xml"), treader = path.join(SHARED, "treader.xml");
  if (existsSync(car) && existsSync(treader)) pairs.push({ label: "car.xml vs treader.xml (../shared)", left: readFileSync(car, "utf8"), right: readFileSync(treader, "utf8") });
  else console.log(`(no ${car}: the shared pair is skipped)`);

  for (const pair of pairs) {
    const L = await upload(pair.left), R = await upload(pair.right);
    const posted = await me.post("/api/bouts", { left: L.id, right: R.id, seconds: SECONDS });
    if (posted.status !== 202) throw new Error(`challenge: ${posted.status} ${posted.text}`);
    const bout = await waitFor(async () => { const x = (await me.get(`/api/bouts/${posted.json.id}`)).json; return x.status === "done" ? x : null; },
      { timeout: 120000, what: "the bout" });
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 860 } });
    const page = await ctx.newPage();
    await page.addInitScript(() => {
      window.sodaBench = { ts: [], frames: [], on: false, push(t, f) { if (this.on) { this.ts.push(t); this.frames.push(f); } } };
    });
    const results = [];
    for (let run = 0; run < RUNS; run++) {
      await page.goto(`${server.url}/bouts/${bout.id}?autoplay=0`);
      await page.waitForFunction(() => /^0 \//.test(document.querySelector(".frame-counter")?.textContent || ""), null, { timeout: 60000 });
      const decodeMs = Number(await page.getAttribute(".player", "data-decode-ms"));
      await page.waitForTimeout(300);
      await page.evaluate(() => { window.sodaBench.ts = []; window.sodaBench.frames = []; window.sodaBench.draw = []; window.sodaBench.on = true; });
      await page.keyboard.press(" ");
      await page.waitForTimeout(10000);
      const { ts, frames, draw } = await page.evaluate(() => { window.sodaBench.on = false; return { ts: window.sodaBench.ts, frames: window.sodaBench.frames, draw: window.sodaBench.draw }; });
      await page.keyboard.press(" ");
      const iv = ts.slice(1).map((t, i) => t - ts[i]);
      const nominal = median(iv);
      const late = iv.filter((d) => d > nominal * 1.5).length;
      const span = (ts[ts.length - 1] - ts[0]) / 1000;
      const shown = new Set(frames);
      const first = frames[0], last = frames[frames.length - 1];
      const expected = last - first + 1;
      const missed = expected - shown.size;
      results.push({ drawMs: median(draw), drawP99: [...draw].sort((x, y) => x - y)[Math.floor(draw.length * 0.99)], decodeMs, rafHz: 1000 / nominal, late, intervals: iv.length, worstMs: Math.max(...iv), span,
        replayFps: (last - first) / span, missed, expected });
      if (run === 0) await screenshot(page, `bench-viewer-${pair.label.split(" ")[0].replace(/\W/g, "")}`);
    }
    await ctx.close();
    const header = `${pair.label}: bout ${bout.id}, ${bout.seconds} s, ${L.masses}+${R.masses} masses, ${L.springs + L.muscles}+${R.springs + R.muscles} links`;
    console.log(header);
    for (const r of results) {
      console.log(`  run: draw ${r.drawMs.toFixed(2)} ms (p99 ${r.drawP99.toFixed(2)}), decode ${r.decodeMs.toFixed(0)} ms, rAF ${r.rafHz.toFixed(1)} Hz, late display frames ${r.late}/${r.intervals} (worst ${r.worstMs.toFixed(1)} ms), replay ${r.replayFps.toFixed(1)} frames/s, replay frames never shown ${r.missed}/${r.expected}`);
    }
    console.log(`  median of ${RUNS}: draw ${median(results.map((r) => r.drawMs)).toFixed(2)} ms per frame, decode ${median(results.map((r) => r.decodeMs)).toFixed(0)} ms, rAF ${median(results.map((r) => r.rafHz)).toFixed(1)} Hz, ` +
      `late display frames ${median(results.map((r) => r.late))} of ~${median(results.map((r) => r.intervals))}, ` +
      `replay ${median(results.map((r) => r.replayFps)).toFixed(1)} frames/s, replay frames never shown ${median(results.map((r) => r.missed))} of ${median(results.map((r) => r.expected))}`);
  }
} finally {
  await browser.close();
  await server.stop();
}
