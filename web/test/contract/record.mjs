// Records the exchanges the web tests have with the real server, in the format of
// tests/server/contract_recorder.cpp (one JSON object a line), for ./exchanges.test.mjs.
// Off unless SODASUMO_CONTRACT_DIR names a folder; each node process writes its own file.

import { appendFileSync, mkdirSync } from "node:fs";
import path from "node:path";

const DIR = process.env.SODASUMO_CONTRACT_DIR || "";
const MAX_BODY = 256 * 1024;   // as the C++ recorder: bigger bodies are recorded as their size
let file = null;

export const recording = DIR !== "";

function write(line) {
  if (!recording) return;
  if (!file) {
    mkdirSync(DIR, { recursive: true });
    file = path.join(DIR, `web-${process.pid}.jsonl`);
  }
  appendFileSync(file, JSON.stringify(line) + "\n");
}

function putBody(line, key, body) {
  if (body == null) body = "";
  if (body.length <= MAX_BODY) line[key] = body;
  else line[`${key}_size`] = body.length;
}

const isText = (type) => /json|yaml|^text\//.test(type || "");

/** One HTTP exchange; `target` is the path and query. */
export function recordHttp({ method, target, requestType = "", request = "", status, responseType = "", response = "", test = "" }) {
  const line = { kind: "http", method, target, status, request_type: requestType, response_type: responseType, test };
  putBody(line, "request", request);
  if (isText(responseType)) putBody(line, "response", response);
  else { line.response = ""; line.response_size = response.length; }
  write(line);
}

/** A WebSocket text message from the server on `target`. */
export function recordWsText(target, message, test = "") {
  write({ kind: "ws", target, message, test });
}

const LOOPBACK = new Set(["127.0.0.1", "localhost", "[::1]"]);

/**
 * Records what a Playwright browser context exchanges with the test server on loopback: the API
 * answers the page fetched and the live WebSocket's text messages.
 */
export function recordContext(context, test = "web") {
  if (!recording) return;
  context.on("response", async (res) => {
    const url = new URL(res.url());
    if (!LOOPBACK.has(url.hostname)) return;
    if (!url.pathname.startsWith("/api/") && url.pathname !== "/healthz" && url.pathname !== "/metrics") return;
    const req = res.request();
    let body = "";
    try { body = await res.text(); } catch { return; }   // the page went away first
    recordHttp({ method: req.method(), target: url.pathname + url.search, requestType: req.headers()["content-type"] || "",
      request: req.postData() || "", status: res.status(), responseType: res.headers()["content-type"] || "", response: body, test });
  });
  const watch = (page) => page.on("websocket", (ws) => {
    const url = new URL(ws.url());
    ws.on("framereceived", (f) => { if (typeof f.payload === "string") recordWsText(url.pathname + url.search, f.payload, test); });
  });
  context.on("page", watch);
  for (const p of context.pages()) watch(p);
}
