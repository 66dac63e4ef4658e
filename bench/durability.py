#!/usr/bin/env python3
"""The cost of --synchronous full against normal (docs/server.md, "Durability").

  bench/durability.py [BUILD_DIR] [--uploads 300] [--runs 3]

Each run starts the server binary on loopback with a fresh database in the same folder
(so the same disk), uploads UPLOADS new models one after another over one keep-alive
connection (each upload is one committed transaction: the model and its placement
matches), and reports uploads per second. The two modes alternate run by run in one
invocation; the medians and their ratio are printed.
"""
import argparse
import http.client
import json
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def variant(xml, n):
    matches = list(re.finditer(r'(<field name="y">\s*<double>)([^<]+)(</double>)', xml))
    m = matches[n % len(matches)]
    y = float(m.group(2)) + 0.0001 * (n + 1)
    return xml[:m.start(2)] + repr(y) + xml[m.end(2):]


def run(server, folder, mode, uploads, xml, tag):
    db = os.path.join(folder, f"{tag}.db")
    port_file = db + ".port"
    proc = subprocess.Popen([server, "--listen", "127.0.0.1:0", "--db", db, "--port-file", port_file,
                             "--log-level", "warn", "--no-ladder", "--placement-matches", "0",
                             "--upload-quota", "100000", "--costly-per-minute", "10000000",
                             "--synchronous", mode], stderr=subprocess.DEVNULL)
    try:
        for _ in range(400):
            if os.path.exists(port_file) and open(port_file).read().strip():
                break
            time.sleep(0.05)
        port = int(open(port_file).read())
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        c.request("POST", "/api/accounts", json.dumps({"name": "bench"}))
        token = json.loads(c.getresponse().read())["token"]
        headers = {"Authorization": f"Bearer {token}", "Content-Type": "application/xml"}
        started = time.perf_counter()
        for i in range(uploads):
            c.request("POST", "/api/models", variant(xml, i), headers)
            r = c.getresponse()
            r.read()
            if r.status != 201:
                raise SystemExit(f"upload {i}: {r.status}")
        return uploads / (time.perf_counter() - started)
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=60)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--uploads", type=int, default=300)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--dir", default=None, help="folder for the databases (default: a temp folder)")
    args = ap.parse_args()
    server = os.path.join(args.build, "server", "sodasumo-server")
    with open(os.path.join(ROOT, "models", "inchworm.xml")) as f:
        xml = f.read()
    rates = {"normal": [], "full": []}
    with tempfile.TemporaryDirectory(prefix="sodasumo-durability-", dir=args.dir) as folder:
        for r in range(args.runs):
            for mode in ("normal", "full"):
                rates[mode].append(run(server, folder, mode, args.uploads, xml, f"{mode}{r}"))
                print(f"run {r + 1} {mode:6s}: {rates[mode][-1]:8.1f} uploads/s", flush=True)
    med = {m: statistics.median(v) for m, v in rates.items()}
    print(f"median uploads/s: normal {med['normal']:.1f}, full {med['full']:.1f}; "
          f"full/normal = {med['full'] / med['normal']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
