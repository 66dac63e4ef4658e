// Many WebSocket viewers of one live bout (docs/benchmarks.md, "Live viewers").
//
// Starts the real server binary on loopback with its own database, uploads two
// project models, and for each run broadcasts one live bout to N viewers (plus
// optional stalled ones that never read), measuring over a window in which all
// of them are connected:
//   - the server's CPU time (utime + stime from /proc/PID/stat) per wall second,
//     per frame and per frame per viewer;
//   - frames each viewer missed (a delta that does not follow the frame before)
//     and `skipped` notices;
//   - the server's resident memory at the start and the end of the window.
// A 1-viewer run in the same invocation is the baseline; each size runs
// --runs times and the medians are printed. After each many-viewer run,
// send_floor.c (compiled here with cc) sends messages of the same mean size
// to as many loopback connections at the same pace with bare send() calls:
// the kernel's share alone, which no server can go below (--floor 0 skips it).
//
//   node bench/live/viewers.mjs --server build/release/server/sodasumo-server \
//        [--viewers 1000] [--stalled 10] [--seconds 30] [--runs 3] [--floor 1]
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
const serverBin = args.server ?? join(root, 'build/release/server/sodasumo-server');
const viewers = Number(args.viewers ?? 1000);
const stalled = Number(args.stalled ?? 0);
const seconds = Number(args.seconds ?? 30);
const runs = Number(args.runs ?? 3);
const floor = (args.floor ?? '1') !== '0';
const ticks = 100;  // USER_HZ on Linux

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

function cpuTimes(pid) {
  const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  return { user: Number(fields[11]) / ticks, system: Number(fields[12]) / ticks };  // utime, stime
}
const cpuSeconds = (pid) => { const t = cpuTimes(pid); return t.user + t.system; };
function rssMiB(pid) {
  const m = readFileSync(`/proc/${pid}/status`, 'utf8').match(/VmRSS:\s+(\d+) kB/);
  return Number(m[1]) / 1024;
}

// A record's kind and frame: kind byte, varint length, varint frame.
function readVarint(b, pos) {
  let v = 0, scale = 1;
  for (;;) { const x = b[pos++]; v += (x & 0x7f) * scale; if (x < 0x80) return [v, pos]; scale *= 128; }
}
function recordFrame(b) {
  const kind = b[0];
  if (kind !== 1 && kind !== 2) return [kind, -1];
  let [, pos] = readVarint(b, 1);
  const [frame] = readVarint(b, pos);
  return [kind, frame];
}

async function startServer(dir) {
  const portFile = join(dir, 'port');
  const proc = spawn(serverBin, ['--listen', '127.0.0.1:0', '--db', join(dir, 'bench.db'), '--port-file', portFile,
    '--no-ladder', '--workers', '1', '--io-threads', '2', '--log-level', 'warn',
    '--max-viewers', String(viewers + stalled + 10)], { stdio: ['ignore', 'ignore', 'inherit'] });
  for (let i = 0; i < 100 && !existsSync(portFile); i++) await sleep(100);
  const port = Number(readFileSync(portFile, 'utf8'));
  return { proc, port };
}

async function api(port, method, path, body, token, type = 'application/json') {
  const res = await fetch(`http://127.0.0.1:${port}${path}`, {
    method, body, headers: { 'content-type': type, ...(token ? { authorization: `Bearer ${token}` } : {}) } });
  const text = await res.text();
  if (!res.ok) throw new Error(`${method} ${path}: ${res.status} ${text}`);
  return JSON.parse(text);
}

function viewer(port, id, { stall = false } = {}) {
  const v = { frames: 0, bytes: 0, missed: 0, skipped: 0, last: -1, open: false, done: false, ws: null };
  v.ws = new WebSocket(`ws://127.0.0.1:${port}/api/bouts/${id}/live`, { perMessageDeflate: false });
  v.ws.on('open', () => { v.open = true; if (stall) v.ws._socket.pause(); });
  v.ws.on('message', (data, binary) => {
    if (!binary) {
      const j = JSON.parse(data.toString());
      if (j.type === 'skipped') v.skipped++;
      if (j.type === 'result') v.done = true;
      return;
    }
    const [kind, frame] = recordFrame(data);
    if (frame < 0) return;
    if (kind === 2 && v.last >= 0 && frame !== v.last + 1) v.missed += frame - v.last - 1;
    v.last = frame;
    v.frames++;
    v.bytes += data.length;
  });
  v.ws.on('error', () => {});
  return v;
}

async function run(port, token, left, right, n) {
  const bout = await api(port, 'POST', '/api/bouts', JSON.stringify({ left, right, seconds, live: true }), token);
  const all = [];
  for (let i = 0; i < n; i++) all.push(viewer(port, bout.id));
  const stuck = [];
  for (let i = 0; i < stalled && n > 1; i++) stuck.push(viewer(port, bout.id, { stall: true }));
  // Everyone connected and receiving, then a window well inside the bout.
  while (all.some((v) => v.frames === 0)) await sleep(50);
  await sleep(1000);
  const window = Math.max(2, seconds - 8);
  const u0 = cpuTimes(serverPid);
  const c0 = cpuSeconds(serverPid), r0 = rssMiB(serverPid), t0 = performance.now();
  const f0 = all.map((v) => v.frames);
  let rssPeak = r0;
  for (let s = 0; s < window * 4; s++) { await sleep(250); rssPeak = Math.max(rssPeak, rssMiB(serverPid)); }
  const u1 = cpuTimes(serverPid);
  const c1 = cpuSeconds(serverPid), r1 = rssMiB(serverPid), t1 = performance.now();
  const framesInWindow = median(all.map((v, i) => v.frames - f0[i]));
  while (!all.every((v) => v.done)) await sleep(100);
  for (const v of [...all, ...stuck]) v.ws.terminate();
  const wall = (t1 - t0) / 1000, cpu = c1 - c0;
  return {
    n, cpuShare: cpu / wall, userShare: (u1.user - u0.user) / wall, systemShare: (u1.system - u0.system) / wall,
    framesPerSecond: framesInWindow / wall,
    microsPerFramePerViewer: (cpu / (framesInWindow * n)) * 1e6,
    missed: all.reduce((a, v) => a + v.missed, 0), skipped: all.reduce((a, v) => a + v.skipped, 0),
    rss: [r0, rssPeak, r1], window,
    meanFrameBytes: all[0].frames ? all[0].bytes / all[0].frames : 0,
  };
}

function floorShare(bin, n, bytes, window) {
  const out = JSON.parse(execFileSync(bin, [String(n), String(Math.round(bytes)), String(window)],
    { encoding: 'utf8' }));
  return { cpuShare: (out.user + out.system) / out.seconds, userShare: out.user / out.seconds,
    systemShare: out.system / out.seconds };
}

let serverPid = 0;
const dir = mkdtempSync(join(tmpdir(), 'sodasumo-live-bench-'));
const { proc, port } = await startServer(dir);
serverPid = proc.pid;
try {
  const { token } = await api(port, 'POST', '/api/accounts', JSON.stringify({ name: 'bench' }));
  const ids = [];
  for (const name of ['bulldozer', 'big_wheel']) {
    const m = await api(port, 'POST', `/api/models`, readFileSync(join(root, 'models', `${name}.xml`)), token, 'application/xml');
    ids.push(m.id);
  }
  let floorBin = null;
  if (floor) {
    floorBin = join(dir, 'send_floor');
    execFileSync('cc', ['-O2', '-o', floorBin, join(here, 'send_floor.c')]);
  }
  const results = { 1: [], [viewers]: [] };
  const floors = [];
  for (let r = 0; r < runs; r++) {
    for (const n of [1, viewers]) {
      const x = await run(port, token, ids[0], ids[1], n);
      results[n].push(x);
      console.error(`run ${r + 1} n=${n}: cpu ${(100 * x.cpuShare).toFixed(1)}% of a core ` +
        `(user ${(100 * x.userShare).toFixed(1)}%, system ${(100 * x.systemShare).toFixed(1)}%), ` +
        `${x.framesPerSecond.toFixed(1)} frames/s, ${x.microsPerFramePerViewer.toFixed(2)} us/frame/viewer, ` +
        `missed ${x.missed}, skipped ${x.skipped}, rss ${x.rss.map((m) => m.toFixed(1)).join('/')} MiB`);
      if (floorBin && n === viewers) {
        const f = floorShare(floorBin, n, x.meanFrameBytes, x.window);
        floors.push(f);
        console.error(`run ${r + 1} floor: bare send() of ${Math.round(x.meanFrameBytes)} B to ${n} ` +
          `connections: ${(100 * f.cpuShare).toFixed(1)}% of a core (user ${(100 * f.userShare).toFixed(1)}%, ` +
          `system ${(100 * f.systemShare).toFixed(1)}%)`);
      }
    }
  }
  const summary = (xs) => ({
    cpu_percent_of_one_core: +(100 * median(xs.map((x) => x.cpuShare))).toFixed(1),
    user_percent: +(100 * median(xs.map((x) => x.userShare))).toFixed(1),
    system_percent: +(100 * median(xs.map((x) => x.systemShare))).toFixed(1),
    frames_per_second: +median(xs.map((x) => x.framesPerSecond)).toFixed(1),
    us_per_frame_per_viewer: +median(xs.map((x) => x.microsPerFramePerViewer)).toFixed(2),
    missed_frames: xs.reduce((a, x) => a + x.missed, 0),
    skipped: xs.reduce((a, x) => a + x.skipped, 0),
    rss_mib_start_peak_end: xs[xs.length - 1].rss.map((m) => +m.toFixed(1)),
  });
  const base = summary(results[1]), many = summary(results[viewers]);
  const report = { seconds, stalled, runs, baseline_1_viewer: base, [`viewers_${viewers}`]: many,
    cpu_ratio: +(many.cpu_percent_of_one_core / base.cpu_percent_of_one_core).toFixed(1) };
  if (floors.length) {
    const f = +(100 * median(floors.map((x) => x.cpuShare))).toFixed(1);
    report.send_floor = {
      cpu_percent_of_one_core: f,
      user_percent: +(100 * median(floors.map((x) => x.userShare))).toFixed(1),
      system_percent: +(100 * median(floors.map((x) => x.systemShare))).toFixed(1),
    };
    report.server_over_floor_percent = +(many.cpu_percent_of_one_core - f).toFixed(1);
    report.server_to_floor_ratio = +(many.cpu_percent_of_one_core / f).toFixed(2);
  }
  console.log(JSON.stringify(report, null, 2));
} finally {
  proc.kill('SIGTERM');
  await sleep(500);
  rmSync(dir, { recursive: true, force: true });
}
