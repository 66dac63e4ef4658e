// Leaderboard of 1,000 models: first contentful paint (and the time until the first page of rows
// is in the table) in headless Chromium on loopback, median of several loads.
//
//   node bench/ladder_fcp.mjs [--models 1000] [--runs 7]
//
// Seeds the models by uploading generated variants of the project's creatures through the API
// (one account, --upload-quota raised: the admin token owns no models, so it cannot upload).

import { readdirSync } from "node:fs";
import { startServer, client, register, variant, launchBrowser, MODELS, screenshot } from "../test/helpers.mjs";

const arg = (name, dflt) => { const i = process.argv.indexOf(`--${name}`); return i > 0 ? Number(process.argv[i + 1]) : dflt; };
const COUNT = arg("models", 1000);
const RUNS = arg("runs", 7);
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };

const server = await startServer({ seed: false, args: ["--no-ladder", "--placement-matches", "0", "--upload-quota", "100000", "--log-level", "error"] });
const browser = await launchBrowser();
try {
  const token = await register(server.url, "seeder");
  const me = client(server.url, token);
  const files = readdirSync(MODELS).filter((f) => f.endsWith(".xml")).sort();
  const t0 = Date.now();
  let next = 0;
  const worker = async () => {
    while (next < COUNT) {
      const i = next++;
      const r = await me.post("/api/models", variant(files[i % files.length], i, `gen_${String(i).padStart(4, "0")}`));
      if (r.status !== 201) throw new Error(`upload ${i}: ${r.status} ${r.text}`);
    }
  };
  await Promise.all([worker(), worker(), worker(), worker()]);
  const total = (await me.get("/api/ladder?limit=1")).json.total;
  console.log(`seeded ${COUNT} models in ${((Date.now() - t0) / 1000).toFixed(1)} s; ladder total ${total}`);

  const fcp = [], rows = [], load = [];
  for (let run = 0; run < RUNS; run++) {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 860 } });
    const page = await ctx.newPage();
    await page.goto(`${server.url}/`, { waitUntil: "load" });
    await page.waitForSelector("table.ladder tbody tr[data-model]");
    const m = await page.evaluate(() => {
      const paint = performance.getEntriesByName("first-contentful-paint")[0];
      const nav = performance.getEntriesByType("navigation")[0];
      const rowsMark = performance.getEntriesByName("ladder-rows")[0];
      return { fcp: paint ? paint.startTime : NaN, load: nav.loadEventEnd, rows: rowsMark ? rowsMark.startTime : NaN };
    });
    fcp.push(m.fcp); rows.push(m.rows); load.push(m.load);
    if (run === 0) {
      await screenshot(page, "bench-ladder-1000");
      await page.click("a[rel=next]");
      await page.waitForFunction(() => document.querySelector("table.ladder tbody tr .rank")?.textContent === "51");
      console.log(`paging: ${await page.textContent(".pager .muted")}`);
    }
    await ctx.close();
  }
  console.log(`first contentful paint: median ${median(fcp).toFixed(0)} ms (runs: ${fcp.map((x) => x.toFixed(0)).join(", ")})`);
  console.log(`first page of 50 rows in the table: median ${median(rows).toFixed(0)} ms; load event: median ${median(load).toFixed(0)} ms`);
} finally {
  await browser.close();
  await server.stop();
}
