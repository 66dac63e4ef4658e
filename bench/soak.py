#!/usr/bin/env python3
"""Soak benchmark (docs/benchmarks.md): the real server under a mixed load for a long time.

  bench/soak.py [--seconds 3600] [--clients 200] [--build build/release] [--json]

Starts the server binary on loopback with its own temporary database and the project's
models (seeded, ladder running), then runs CLIENTS client threads until SECONDS pass, each
looping with a short think time over a mix of:

  reads      GET /api/ladder, /api/models, /api/bouts, /api/bouts/{id}
  uploads    POST /api/models with a project model moved a little (so it is new)
  challenges POST /api/bouts between random models, 1-20 s, either rule set
  replays    GET /api/bouts/{id}/replay of a finished bout
  viewers    WebSocket /api/bouts/{id}/live (finished bouts: replays; queued ones: waits)
             and /api/tv, read for a few seconds, then closed

It samples the server's RSS (/proc/PID/status) every few seconds and prints the requests
by kind and status, whether the server crashed, the RSS at start, after warm-up, at the
end and its maximum, and whether memory stayed flat (within 10 %) after warm-up.

Python 3 standard library only; the WebSocket client is a small hand-rolled one (RFC 6455,
client frames masked, pings answered). Loopback only; every loop is bounded by the deadline
and every socket has a timeout, so the script always stops itself and the server.
"""
import argparse
import base64
import collections
import http.client
import json
import os
import random
import re
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = os.path.join(ROOT, "models")
HOST = "127.0.0.1"


def find_server(build):
    for b in ([build] if build else []) + [os.path.join(ROOT, "build", "release"),
                                           os.path.join(ROOT, "build", "dev")]:
        path = os.path.join(b, "server", "sodasumo-server")
        if os.path.exists(path):
            return path
    raise SystemExit("soak: no server binary; build it first (cmake --build --preset release)")


def rss_kib(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def variant(xml, n):
    """The same creature with one mass moved a little: a new model to the server."""
    matches = list(re.finditer(r'(<field name="y">\s*<double>)([^<]+)(</double>)', xml))
    m = matches[n % len(matches)]
    y = float(m.group(2)) + 0.0001 * (n % 5000 + 1) * (1 + n // 5000)
    return xml[:m.start(2)] + repr(y) + xml[m.end(2):]


class Stats:
    def __init__(self):
        self.lock = threading.Lock()
        self.counts = collections.Counter()  # (kind, status)
        self.latency = collections.defaultdict(list)

    def add(self, kind, status, seconds):
        with self.lock:
            self.counts[(kind, status)] += 1
            lat = self.latency[kind]
            if len(lat) < 200000:
                lat.append(seconds)


class Shared:
    """What the clients learn as they go: model and bout ids."""

    def __init__(self):
        self.lock = threading.Lock()
        self.models = []
        self.done = []
        self.queued = []

    def pick(self, name):
        with self.lock:
            items = getattr(self, name)
            return random.choice(items) if items else None


def ws_connect(port, path, timeout, token=None):
    s = socket.create_connection((HOST, port), timeout=timeout)
    key = base64.b64encode(os.urandom(16)).decode()
    lines = [f"GET {path} HTTP/1.1", f"Host: {HOST}:{port}", "Upgrade: websocket", "Connection: Upgrade",
             f"Sec-WebSocket-Key: {key}", "Sec-WebSocket-Version: 13"]
    if token:
        lines.append(f"Authorization: Bearer {token}")
    s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        chunk = s.recv(4096)
        if not chunk:
            raise ConnectionError("closed during the handshake")
        head += chunk
        if len(head) > 65536:
            raise ConnectionError("handshake too long")
    status = int(head.split(b" ", 2)[1])
    rest = head.split(b"\r\n\r\n", 1)[1]
    return s, status, rest


def ws_send(s, opcode, payload=b""):
    mask = os.urandom(4)
    n = len(payload)
    header = bytes([0x80 | opcode])
    if n < 126:
        header += bytes([0x80 | n])
    elif n < 65536:
        header += bytes([0x80 | 126]) + struct.pack("!H", n)
    else:
        header += bytes([0x80 | 127]) + struct.pack("!Q", n)
    masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
    s.sendall(header + mask + masked)


def ws_watch(port, path, seconds, token=None):
    """Reads a WebSocket stream for up to `seconds`; returns (status, messages, close_code)."""
    s, status, buf = ws_connect(port, path, 10, token)
    if status != 101:
        s.close()
        return status, 0, None
    messages = 0
    close_code = None
    until = time.monotonic() + seconds

    def need(n):
        nonlocal buf
        while len(buf) < n:
            left = until - time.monotonic()
            if left <= 0:
                raise TimeoutError
            s.settimeout(min(left, 15))
            chunk = s.recv(65536)
            if not chunk:
                raise ConnectionError("closed")
            buf += chunk

    try:
        while time.monotonic() < until:
            need(2)
            b0, b1 = buf[0], buf[1]
            opcode, n, at = b0 & 0x0F, b1 & 0x7F, 2
            if n == 126:
                need(4)
                n, at = struct.unpack("!H", buf[2:4])[0], 4
            elif n == 127:
                need(10)
                n, at = struct.unpack("!Q", buf[2:10])[0], 10
            need(at + n)
            payload, buf = buf[at:at + n], buf[at + n:]
            if opcode == 0x9:
                ws_send(s, 0xA, payload)
            elif opcode == 0x8:
                close_code = struct.unpack("!H", payload[:2])[0] if len(payload) >= 2 else 1005
                break
            elif opcode in (0x1, 0x2, 0x0):
                messages += 1
        if close_code is None:
            ws_send(s, 0x8, struct.pack("!H", 1000))
    except (TimeoutError, socket.timeout, ConnectionError, OSError):
        pass
    finally:
        s.close()
    return 101, messages, close_code


class Client(threading.Thread):
    WEIGHTS = [("ladder", 22), ("models", 10), ("bouts", 12), ("bout", 12), ("upload", 6),
               ("challenge", 8), ("replay", 14), ("live", 8), ("tv", 4), ("healthz", 4)]

    def __init__(self, n, port, deadline, stats, shared, xmls, think):
        super().__init__(daemon=True)
        self.n, self.port, self.deadline = n, port, deadline
        self.stats, self.shared, self.xmls, self.think = stats, shared, xmls, think
        self.token = None
        self.conn = None
        self.uploads = 0
        kinds, weights = zip(*self.WEIGHTS)
        self.kinds, self.weights = kinds, weights

    def request(self, kind, method, path, body=None, ctype="application/json", auth=False):
        headers = {}
        if body is not None:
            headers["Content-Type"] = ctype
        if auth and self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        started = time.monotonic()
        for attempt in range(2):
            try:
                if self.conn is None:
                    self.conn = http.client.HTTPConnection(HOST, self.port, timeout=60)
                self.conn.request(method, path, body=body, headers=headers)
                r = self.conn.getresponse()
                data = r.read()
                if r.getheader("Connection", "").lower() == "close":
                    self.conn.close()
                    self.conn = None
                self.stats.add(kind, r.status, time.monotonic() - started)
                return r.status, data
            except (OSError, http.client.HTTPException) as e:
                if self.conn is not None:
                    self.conn.close()
                self.conn = None
                if attempt == 1:
                    self.stats.add(kind, "error:" + type(e).__name__, time.monotonic() - started)
        return None, b""

    def run(self):
        status, data = self.request("account", "POST", "/api/accounts",
                                    json.dumps({"name": f"soak{self.n}"}).encode())
        if status == 201:
            self.token = json.loads(data)["token"]
        while time.monotonic() < self.deadline:
            kind = random.choices(self.kinds, self.weights)[0]
            try:
                getattr(self, "do_" + kind)()
            except Exception as e:  # a client bug must not end the soak early
                self.stats.add(kind, "client-error:" + type(e).__name__, 0)
            time.sleep(random.uniform(0, self.think))
        if self.conn is not None:
            self.conn.close()

    def do_healthz(self):
        self.request("healthz", "GET", "/healthz")

    def do_ladder(self):
        status, data = self.request("ladder", "GET", "/api/ladder?limit=50")
        if status == 200:
            ids = [row["model"]["id"] for row in json.loads(data).get("ladder", [])]
            if ids:
                with self.shared.lock:
                    self.shared.models = ids

    def do_models(self):
        self.request("models", "GET", f"/api/models?limit=20&offset={random.randrange(0, 40)}")

    def do_bouts(self):
        # The newest bouts are mostly queued; a model's own list reaches its finished ones.
        model = self.shared.pick("models") if random.random() < 0.6 else None
        path = f"/api/bouts?limit=50&model={model}" if model else "/api/bouts?limit=50"
        status, data = self.request("bouts", "GET", path)
        if status == 200:
            bouts = json.loads(data).get("bouts", [])
            done = [b["id"] for b in bouts if b.get("status") == "done"]
            queued = [b["id"] for b in bouts if b.get("status") in ("queued", "running")]
            with self.shared.lock:
                if done:
                    self.shared.done = list(dict.fromkeys(self.shared.done + done))[-500:]
                if queued:
                    self.shared.queued = (self.shared.queued + queued)[-200:]

    def do_bout(self):
        b = self.shared.pick("done") or self.shared.pick("queued")
        if b:
            self.request("bout", "GET", f"/api/bouts/{b}")

    def do_upload(self):
        if not self.token:
            return
        name, xml = random.choice(self.xmls)
        self.uploads += 1
        body = variant(xml, self.n * 1000 + self.uploads).encode()
        self.request("upload", "POST", f"/api/models?name={name}-{self.n}-{self.uploads}", body,
                     "application/xml", auth=True)

    def do_challenge(self):
        a, b = self.shared.pick("models"), self.shared.pick("models")
        if not self.token or not a or not b or a == b:
            return
        body = {"left": a, "right": b, "seconds": random.randint(1, 20),
                "ruleset": random.choice(["arena", "classic"]), "live": random.random() < 0.2}
        status, data = self.request("challenge", "POST", "/api/bouts", json.dumps(body).encode(), auth=True)
        if status == 202:
            with self.shared.lock:
                self.shared.queued.append(json.loads(data)["id"])

    def do_replay(self):
        b = self.shared.pick("done")
        if b:
            self.request("replay", "GET", f"/api/bouts/{b}/replay")

    def watch(self, kind, path, token=None):
        started = time.monotonic()
        left = self.deadline - started
        if left <= 1:
            return
        try:
            status, _, _ = ws_watch(self.port, path, min(left, random.uniform(2, 10)), token)
        except (OSError, ConnectionError, ValueError, IndexError) as e:
            status = "error:" + type(e).__name__
        self.stats.add(kind, status, time.monotonic() - started)

    def do_live(self):
        if random.random() < 0.5:
            b = self.shared.pick("done")
            speed = random.choice([1, 1, 2, 4])
            if b:
                self.watch("live", f"/api/bouts/{b}/live?speed={speed}")
        else:
            b = self.shared.pick("queued")
            if b:
                self.watch("live", f"/api/bouts/{b}/live", self.token)

    def do_tv(self):
        self.watch("tv", "/api/tv")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=3600)
    ap.add_argument("--clients", type=int, default=200)
    ap.add_argument("--build", default=None, help="build folder (default build/release, else build/dev)")
    ap.add_argument("--sample", type=float, default=5, help="seconds between RSS samples")
    ap.add_argument("--warmup", type=float, default=None,
                    help="seconds of warm-up before memory must stay flat (default: a sixth, at most 600)")
    ap.add_argument("--think", type=float, default=0.5, help="a client's longest pause between requests")
    ap.add_argument("--json", action="store_true", help="also print the summary as JSON")
    args = ap.parse_args()
    warmup = args.warmup if args.warmup is not None else min(600.0, args.seconds / 6)
    server = find_server(args.build)
    xmls = []
    for name in sorted(os.listdir(MODELS)):
        if name.endswith(".xml"):
            with open(os.path.join(MODELS, name)) as f:
                xmls.append((name[:-4], f.read()))

    with tempfile.TemporaryDirectory(prefix="sodasumo-soak-") as tmp:
        db, port_file = os.path.join(tmp, "soak.db"), os.path.join(tmp, "port")
        log = open(os.path.join(tmp, "server.log"), "w+")
        # One address for every client: the per-address limits are raised so the soak
        # measures the server, not its limiter (which bench and tests cover separately).
        proc = subprocess.Popen(
            [server, "--listen", f"{HOST}:0", "--db", db, "--port-file", port_file, "--log-level", "warn",
             "--seed-models", MODELS, "--upload-quota", "100000", "--max-queued-challenges", "100000",
             "--accounts-per-hour", "100000", "--costly-per-minute", "10000000",
             "--max-connections-per-address", "100000", "--replay-queue", "64",
             # The smallest cache, so that it is full (and memory flat) well within the warm-up.
             "--replay-cache-mb", "128"],
            stdout=subprocess.DEVNULL, stderr=log)
        port = None
        for _ in range(600):
            if proc.poll() is not None:
                break
            if os.path.exists(port_file) and open(port_file).read().strip():
                port = int(open(port_file).read())
                break
            time.sleep(0.05)
        if port is None:
            proc.kill()
            log.seek(0)
            raise SystemExit("soak: the server did not start:\n" + log.read())

        stats, shared = Stats(), Shared()
        samples = []  # (seconds since start, KiB)
        t0 = time.monotonic()
        deadline = t0 + args.seconds
        stop_sampling = threading.Event()

        def sample():
            while not stop_sampling.is_set():
                kib = rss_kib(proc.pid)
                if kib is not None:
                    samples.append((time.monotonic() - t0, kib))
                stop_sampling.wait(args.sample)

        sampler = threading.Thread(target=sample, daemon=True)
        sampler.start()
        clients = [Client(i, port, deadline, stats, shared, xmls, args.think) for i in range(args.clients)]
        for c in clients:
            c.start()
            time.sleep(0.005)
        last_report = t0
        while time.monotonic() < deadline and proc.poll() is None:
            time.sleep(1)
            if time.monotonic() - last_report >= 60:
                last_report = time.monotonic()
                total = sum(stats.counts.values())
                rss = samples[-1][1] / 1024 if samples else 0
                print(f"soak: {last_report - t0:6.0f} s, {total} requests, RSS {rss:.0f} MiB", flush=True)
        crashed = proc.poll()
        # Requests in flight at the deadline get a minute to finish, all together.
        join_until = time.monotonic() + 60
        for c in clients:
            c.join(timeout=max(0.0, join_until - time.monotonic()))
        stop_sampling.set()
        sampler.join()
        exit_code = crashed
        if crashed is None:
            proc.send_signal(signal.SIGTERM)
            try:
                exit_code = proc.wait(timeout=120)
            except subprocess.TimeoutExpired:
                proc.kill()
                exit_code = "killed after 120 s"
        log.seek(0)
        server_log = log.read()

    def mib(kib):
        return round(kib / 1024, 1) if kib is not None else None

    start_rss = samples[0][1] if samples else None
    after = [k for t, k in samples if t >= warmup]
    warm_rss = after[0] if after else None
    end_rss = samples[-1][1] if samples else None
    max_rss = max(k for _, k in samples) if samples else None
    max_after = max(after) if after else None
    flat = bool(after) and max_after <= 1.10 * warm_rss and end_rss <= 1.10 * warm_rss
    by_kind = collections.defaultdict(dict)
    for (kind, status), n in sorted(stats.counts.items(), key=lambda kv: (kv[0][0], str(kv[0][1]))):
        by_kind[kind][str(status)] = n
    latency = {}
    for kind, values in stats.latency.items():
        v = sorted(values)
        if v:
            latency[kind] = {"median_ms": round(1e3 * v[len(v) // 2], 1),
                             "p99_ms": round(1e3 * v[min(len(v) - 1, int(len(v) * 0.99))], 1)}
    summary = {
        "seconds": args.seconds, "clients": args.clients, "warmup_seconds": warmup,
        "requests": by_kind, "latency": latency,
        "crashed": crashed is not None, "server_exit": exit_code,
        "rss_mib": {"start": mib(start_rss), "after_warmup": mib(warm_rss), "end": mib(end_rss),
                    "max": mib(max_rss), "max_after_warmup": mib(max_after)},
        "memory_flat_within_10_percent": flat,
    }
    print(f"soak: {args.clients} clients for {args.seconds:.0f} s against {server}")
    print("requests by kind and status:")
    for kind, statuses in by_kind.items():
        text = ", ".join(f"{s}: {n}" for s, n in statuses.items())
        lat = latency.get(kind, {})
        print(f"  {kind:10s} {text}   (median {lat.get('median_ms')} ms, p99 {lat.get('p99_ms')} ms)")
    print(f"server crashed: {'yes, exit ' + str(crashed) if crashed is not None else 'no'}; "
          f"exit after SIGTERM: {exit_code}")
    r = summary["rss_mib"]
    print(f"RSS MiB: start {r['start']}, after warm-up ({warmup:.0f} s) {r['after_warmup']}, "
          f"end {r['end']}, max {r['max']} (max after warm-up {r['max_after_warmup']})")
    print(f"memory flat within 10% after warm-up: {'yes' if flat else 'no'}")
    errors = [line for line in server_log.splitlines() if "[error]" in line or "[critical]" in line]
    if errors:
        print(f"server log: {len(errors)} error lines, the first: {errors[0]}")
    if args.json:
        print(json.dumps(summary, indent=2))
    return 0 if crashed is None and exit_code == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
