// Test helpers: start the real sodasumo-server on loopback, drive Chromium via playwright-core,
// talk to the API from node, save screenshots.

import { spawn } from "node:child_process";
import { mkdtempSync, readFileSync, existsSync, mkdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { setTimeout as sleep } from "node:timers/promises";
import { recordHttp, recordContext } from "./contract/record.mjs";

export const WEB_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
export const REPO = path.resolve(WEB_ROOT, "..");
export const MODELS = path.join(REPO, "models");
export const SCREENSHOTS = process.env.WEB_SCREENSHOTS || path.join(REPO, "build", "web-screenshots");
export const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";

/** The server binary: $SODASUMO_SERVER_BIN, else the usual build folders. */
export function serverBinary() {
  const candidates = [process.env.SODASUMO_SERVER_BIN,
    path.join(REPO, "build/web/server/sodasumo-server"),
    path.join(REPO, "build/release/server/sodasumo-server"),
    path.join(REPO, "build/dev/server/sodasumo-server")].filter(Boolean);
  const found = candidates.find((p) => existsSync(p));
  if (!found) throw new Error(`no sodasumo-server binary (set SODASUMO_SERVER_BIN); tried ${candidates.join(", ")}`);
  return found;
}

/**
 * Starts the server on 127.0.0.1:0 with a temp database and this web root. Returns
 * {url, port, adminToken, help, stop()}. Extra flags in `args`; flags this binary does not know
 * (an older server) are dropped, so the tests can skip the features they need.
 */
export async function startServer({ args = [], seed = true } = {}) {
  const bin = serverBinary();
  const help = await helpText(bin);
  const dir = mkdtempSync(path.join(tmpdir(), "sodasumo-web-"));
  const portFile = path.join(dir, "port");
  const adminToken = "sst_" + "ab".repeat(32);
  // Flags as [name, value|null]; later ones (the caller's) replace earlier ones of the same name.
  const pairs = (list) => {
    const out = [];
    for (let i = 0; i < list.length; i++) {
      const hasValue = i + 1 < list.length && !String(list[i + 1]).startsWith("--");
      out.push([list[i], hasValue ? String(list[++i]) : null]);
    }
    return out;
  };
  const merged = new Map();
  for (const [k, v] of pairs(["--listen", "127.0.0.1:0", "--port-file", portFile, "--db", path.join(dir, "test.db"),
    "--web-root", WEB_ROOT, "--admin-token", adminToken, "--log-level", "warn",
    ...(seed ? ["--seed-models", MODELS] : []), ...args])) merged.set(k, v);
  const flags = [];
  for (const [k, v] of merged) {
    if (!help.includes(k)) continue;   // an older server without this feature
    flags.push(k);
    if (v !== null) flags.push(v);
  }
  let stderr = "";
  let exited = null;
  let proc = null;
  const launch = (withFlags) => {
    exited = null;
    proc = spawn(bin, withFlags, { stdio: ["ignore", "ignore", "pipe"] });
    proc.stderr.on("data", (d) => { stderr += d; if (stderr.length > 100000) stderr = stderr.slice(-50000); });
    proc.on("exit", (code, signal) => { exited = { code, signal }; });
  };
  launch(flags);
  const t0 = Date.now();
  let port = null;
  while (Date.now() - t0 < 30000) {
    if (exited) { rmSync(dir, { recursive: true, force: true }); throw new Error(`server exited (${JSON.stringify(exited)}): ${stderr}`); }
    if (existsSync(portFile)) {
      const p = readFileSync(portFile, "utf8").trim();
      if (p) { port = Number(p); break; }
    }
    await sleep(50);
  }
  if (!port) { proc.kill("SIGKILL"); rmSync(dir, { recursive: true, force: true }); throw new Error(`server did not start: ${stderr}`); }
  const url = `http://127.0.0.1:${port}`;
  while (Date.now() - t0 < 30000) {
    try { const r = await fetch(`${url}/healthz`); if (r.ok) break; } catch { /* not yet */ }
    await sleep(50);
  }
  const healthy = async () => {
    const since = Date.now();
    while (Date.now() - since < 30000) {
      if (exited) throw new Error(`server exited (${JSON.stringify(exited)}): ${stderr}`);
      try { const r = await fetch(`${url}/healthz`); if (r.ok) return; } catch { /* not yet */ }
      await sleep(50);
    }
    throw new Error(`server did not come back: ${stderr}`);
  };
  return {
    url, port, adminToken, help, bin, dir,
    get proc() { return proc; },
    get stderr() { return stderr; },
    has: (flag) => help.includes(flag),
    /** kill -9, then the same server on the same port and database file (a crash and a restart). */
    async crashAndRestart() {
      proc.kill("SIGKILL");
      while (!exited) await sleep(20);
      const again = [...flags];
      again[again.indexOf("--listen") + 1] = `127.0.0.1:${port}`;
      launch(again);
      await healthy();
    },
    async stop() {
      if (!exited) {
        proc.kill("SIGTERM");
        const t = Date.now();
        while (!exited && Date.now() - t < 15000) await sleep(50);
        if (!exited) proc.kill("SIGKILL");
      }
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

function helpText(bin) {
  return new Promise((resolve) => {
    const p = spawn(bin, ["--help"], { stdio: ["ignore", "pipe", "ignore"] });
    let out = "";
    p.stdout.on("data", (d) => { out += d; });
    p.on("close", () => resolve(out));
  });
}

/** A small API client for node. Its exchanges are recorded for the contract tests (contract/). */
export function client(url, token = null) {
  const call = async (method, p, body, { raw = false, type } = {}) => {
    const headers = {};
    if (token) headers.Authorization = `Bearer ${token}`;
    let payload;
    if (body !== undefined) {
      if (typeof body === "string") { payload = body; headers["Content-Type"] = type || "application/xml"; }
      else { payload = JSON.stringify(body); headers["Content-Type"] = "application/json"; }
    }
    const res = await fetch(url + p, { method, headers, body: payload });
    if (raw) return res;
    const text = await res.text();
    recordHttp({ method, target: p, requestType: headers["Content-Type"] || "", request: payload ?? "",
      status: res.status, responseType: res.headers.get("content-type") || "", response: text, test: testName() });
    let json = null;
    try { json = JSON.parse(text); } catch { /* not JSON */ }
    return { status: res.status, json, text };
  };
  return {
    get: (p, o) => call("GET", p, undefined, o),
    post: (p, b, o) => call("POST", p, b, o),
    withToken: (t) => client(url, t),
  };
}

export async function register(url, name) {
  const r = await client(url).post("/api/accounts", { name });
  if (r.status !== 201) throw new Error(`register ${name}: ${r.status} ${r.text}`);
  return r.json.token;
}

/** A copy of a project model that the server sees as a new creature (changed springyness, name). */
export function variant(file, i, name) {
  let xml = readFileSync(path.join(MODELS, file), "utf8");
  xml = xml.replace(/(<field name="springyness">\s*<double>)([^<]+)(<\/double>)/, (_, a, v, b) => `${a}${(Number(v) * (1 + (i + 1) * 1e-4)).toPrecision(12)}${b}`);
  if (name) xml = xml.replace(/(<field name="name">\s*<string>)([^<]*)(<\/string>)/, (_, a, _v, b) => `${a}${name}${b}`);
  return xml;
}

export async function waitFor(fn, { timeout = 30000, interval = 200, what = "condition" } = {}) {
  const t0 = Date.now();
  let last;
  while (Date.now() - t0 < timeout) {
    try { last = await fn(); if (last) return last; } catch (e) { last = e; }
    await sleep(interval);
  }
  throw new Error(`timed out waiting for ${what}${last instanceof Error ? `: ${last.message}` : ""}`);
}

/** Chromium; what each of its contexts exchanges with the server is recorded for the contract tests. */
export async function launchBrowser() {
  const { chromium } = await import("playwright-core");
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ["--no-sandbox", "--disable-dev-shm-usage"] });
  const newContext = browser.newContext.bind(browser);
  browser.newContext = async (...args) => {
    const context = await newContext(...args);
    recordContext(context, `${testName()} (Chromium)`);
    return context;
  };
  return browser;
}

// The test file that made a request, for the contract tests' messages.
const testName = () => path.basename(process.argv[1] || "web");

export async function screenshot(page, name) {
  mkdirSync(SCREENSHOTS, { recursive: true });
  const file = path.join(SCREENSHOTS, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}

/** Collects page errors and console errors, so a test can assert there were none. */
export function watchErrors(page) {
  const errors = [];
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
  return errors;
}
