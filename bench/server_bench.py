#!/usr/bin/env python3
"""Server benchmarks (docs/benchmarks.md): run outside CI, on a quiet machine.

  bench/server_bench.py [BUILD_DIR]      (default build/release)

1. GET /api/ladder with 1,000 models, by wrk on the same 2-core machine
   (1 thread, 32 connections, 10 s, three runs; median requests/s and p99),
   against GET /healthz in the same invocation as the baseline.
2. Bouts completed per second by the worker pool on the project's own
   models (ladder running, default settings: arena, 60 s), over 60 s.
3. How long a new upload takes to reach 10 rated matches on that ladder.
"""
import json
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "release")
SERVER = os.path.join(BUILD, "server", "sodasumo-server")
MODELS = os.path.join(ROOT, "models")


def request(port, method, path, body=None, token=None, ctype="application/json"):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=body, method=method)
    if token:
        req.add_header("Authorization", f"Bearer {token}")
    if body is not None:
        req.add_header("Content-Type", ctype)
    try:
        with urllib.request.urlopen(req) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def start(db, *args):
    port_file = db + ".port"
    proc = subprocess.Popen([SERVER, "--listen", "127.0.0.1:0", "--db", db, "--port-file", port_file,
                             "--log-level", "warn", *args], stderr=subprocess.DEVNULL)
    for _ in range(200):
        if os.path.exists(port_file) and open(port_file).read().strip():
            return proc, int(open(port_file).read())
        time.sleep(0.05)
    raise SystemExit("the server did not start")


def stop(proc):
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=60)


def variant(xml, n):
    """The same creature with one mass moved a little: a new model to the server."""
    matches = list(re.finditer(r'(<field name="y">\s*<double>)([^<]+)(</double>)', xml))
    m = matches[n % len(matches)]
    y = float(m.group(2)) + 0.001 * (n + 1)
    return xml[:m.start(2)] + repr(y) + xml[m.end(2):]


def wrk(port, path, connections=32):
    out = subprocess.run(["wrk", "-t1", f"-c{connections}", "-d10s", "--latency", f"http://127.0.0.1:{port}{path}"],
                         capture_output=True, text=True, check=True).stdout
    rps = float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))
    p99 = re.search(r"99%\s+([\d.]+)(us|ms|s)", out)
    scale = {"us": 1e-3, "ms": 1.0, "s": 1e3}[p99.group(2)]
    return rps, float(p99.group(1)) * scale


def upload_variants(port, n):
    """n variants of the project's models, uploaded by a new account (the server needs
    --upload-quota and --costly-per-minute raised for this)."""
    _, body = request(port, "POST", "/api/accounts", json.dumps({"name": "bench"}).encode())
    token = json.loads(body)["token"]
    bases = [open(os.path.join(MODELS, f)).read() for f in sorted(os.listdir(MODELS)) if f.endswith(".xml")]
    for i in range(n):
        status, body = request(port, "POST", f"/api/models?name=m{i}", variant(bases[i % len(bases)], i).encode(),
                               token, "application/xml")
        if status != 201:
            raise SystemExit(f"upload {i}: {status} {body[:200]}")


def ladder_benchmark(tmp):
    proc, port = start(os.path.join(tmp, "ladder.db"), "--no-ladder", "--placement-matches", "0",
                       "--upload-quota", "100000", "--costly-per-minute", "1000000")
    try:
        upload_variants(port, 1000)
        print("GET /api/ladder, 1,000 models; wrk -t1 -c32 -d10s, 3 runs each, interleaved")
        runs = {"/api/ladder": [], "/api/ladder?offset=500&limit=50": [], "/healthz": []}
        for _ in range(3):
            for path in runs:
                runs[path].append(wrk(port, path))
        for path, r in runs.items():
            rps = statistics.median(x[0] for x in r)
            p99 = statistics.median(x[1] for x in r)
            print(f"  {path:34s} median {rps:9.0f} req/s   p99 {p99:6.2f} ms   runs {[round(x[0]) for x in r]}")
        base = statistics.median(x[0] for x in runs["/healthz"])
        print(f"  ladder / healthz: {statistics.median(x[0] for x in runs['/api/ladder']) / base:.2f}x")
    finally:
        stop(proc)


def metric(port, name):
    _, body = request(port, "GET", "/metrics")
    return sum(float(v) for v in re.findall(rf"^{name}\{{[^}}]*status=\"done\"\}} ([\d.e+]+)$", body.decode(), re.M))


def pool_benchmark(tmp):
    proc, port = start(os.path.join(tmp, "pool.db"), "--seed-models", MODELS)
    try:
        time.sleep(5)
        t0, n0 = time.monotonic(), metric(port, "sodasumo_bouts_total")
        time.sleep(60)
        t1, n1 = time.monotonic(), metric(port, "sodasumo_bouts_total")
        print(f"worker pool ({os.cpu_count()} cores, default workers), project models, arena 60 s: "
              f"{(n1 - n0) / (t1 - t0):.1f} bouts/s over {t1 - t0:.0f} s")
        _, body = request(port, "POST", "/api/accounts", json.dumps({"name": "newcomer"}).encode())
        token = json.loads(body)["token"]
        xml = variant(open(os.path.join(MODELS, "caterpillar.xml")).read(), 7)
        start_time = time.monotonic()
        _, body = request(port, "POST", "/api/models?name=newcomer", xml.encode(), token, "application/xml")
        model = json.loads(body)["id"]
        while True:
            _, body = request(port, "GET", f"/api/models/{model}")
            if json.loads(body)["matches"] >= 10:
                break
            time.sleep(0.1)
        print(f"a new upload reached 10 rated matches in {time.monotonic() - start_time:.1f} s")
    finally:
        stop(proc)


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        ladder_benchmark(tmp)
        pool_benchmark(tmp)
