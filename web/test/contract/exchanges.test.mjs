// The contract: every exchange the server's tests and the web tests recorded (in
// $SODASUMO_CONTRACT_DIR, see record.mjs) matches docs/openapi.yaml, and every route, status and
// live message type the document lists is exercised by some test, or is in ./unexercised.txt
// with the reason why not. scripts/test.sh records the ctest suites and the web tests, then runs
// this; it skips itself without SODASUMO_CONTRACT_DIR, and fails when that folder holds nothing.

import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readdirSync, readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { loadContract, checkExchange, isApiTarget } from "./contract.mjs";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const DOC = path.resolve(HERE, "../../../docs/openapi.yaml");
const DIR = process.env.SODASUMO_CONTRACT_DIR || "";

function readExchanges(dir) {
  const out = [];
  for (const f of readdirSync(dir).filter((n) => n.endsWith(".jsonl")).sort()) {
    for (const line of readFileSync(path.join(dir, f), "utf8").split("\n")) {
      if (line) out.push({ ...JSON.parse(line), file: f });
    }
  }
  return out;
}

/** ./unexercised.txt: "METHOD PATH STATUS -- reason" a line; `*` matches any method, path or status. */
export function readAllowlist(file) {
  const entries = [];
  readFileSync(file, "utf8").split("\n").forEach((raw, i) => {
    const line = raw.trim();
    if (!line || line.startsWith("#")) return;
    const m = /^(\S+) (\S+) (\S+)\s+--\s+(.*)$/.exec(line);
    if (!m || !m[4].trim()) throw new Error(`unexercised.txt line ${i + 1}: want "METHOD PATH STATUS -- reason", got "${line}"`);
    entries.push({ method: m[1], path: m[2], status: m[3], reason: m[4].trim(), line: i + 1, used: false });
  });
  return entries;
}

const matches = (e, [method, p, status]) => (e.method === "*" || e.method === method) && (e.path === "*" || e.path === p) && (e.status === "*" || e.status === status);

const recorded = DIR && existsSync(DIR) ? readExchanges(DIR) : [];

test("every recorded exchange matches docs/openapi.yaml", { skip: !DIR && "SODASUMO_CONTRACT_DIR is not set: nothing was recorded" }, async () => {
  // Set but empty: the recording broke, and a pass would prove nothing.
  assert.ok(recorded.length > 0, `nothing recorded in ${DIR}`);
  const contract = await loadContract(DOC);
  const covered = new Map();
  const failures = [];
  let validated = 0, outside = 0;
  for (const ex of recorded) {
    if (ex.kind === "http" && !isApiTarget(ex.target.split("?")[0])) { outside++; continue; }
    const { key, problems } = checkExchange(contract, ex);
    validated++;
    if (key) covered.set(key, (covered.get(key) || 0) + 1);
    for (const p of problems) failures.push(`${p}\n    in ${ex.test || "?"} (${ex.file}): ${ex.method || "WS"} ${ex.target}`);
  }
  // The same problem from many tests: show each once, with how often it happened.
  const counts = new Map();
  for (const f of failures) counts.set(f.split("\n")[0], [(counts.get(f.split("\n")[0])?.[0] || 0) + 1, f]);
  const shown = [...counts.values()].map(([n, f]) => (n > 1 ? `${f}\n    (and ${n - 1} more like it)` : f));

  const wanted = [...contract.documented, ...contract.liveTypes.map((t) => `WS ${t}`)];
  const allow = readAllowlist(path.join(HERE, "unexercised.txt"));
  const unexercised = [], unexplained = [];
  for (const key of wanted) {
    if (covered.has(key)) continue;
    const parts = key.startsWith("WS ") ? ["WS", "-", key.slice(3)] : key.split(" ");
    const entry = allow.find((e) => matches(e, parts));
    unexercised.push(`${key} -- ${entry ? entry.reason : "NO REASON"}`);
    if (entry) entry.used = true; else unexplained.push(key);
  }
  const stale = allow.filter((e) => !e.used).map((e) => `unexercised.txt line ${e.line} (${e.method} ${e.path} ${e.status}) is exercised now, or names nothing: remove it`);

  const summary = `${validated} exchanges validated (${outside} static-file requests outside the API), ` +
    `${covered.size} of ${wanted.length} routes×statuses and live message types exercised, ${unexercised.length} unexercised, each with a reason in unexercised.txt`;
  console.log(summary);
  for (const key of unexercised) console.log(`  unexercised: ${key}`);
  assert.deepEqual(shown, [], `${shown.length} contract violations:\n${shown.join("\n")}`);
  assert.deepEqual(unexplained, [], `exercised by no test and not in web/test/contract/unexercised.txt:\n  ${unexplained.join("\n  ")}`);
  assert.deepEqual(stale, []);
});
