#!/usr/bin/env python3
"""Fleet benchmarks on PostgreSQL (issue 16, docs/scale.md): run outside CI, on a quiet machine.

  scripts/postgres.sh start
  bench/fleet_bench.py "$(scripts/postgres.sh url)" [MODELS_DIR] [BUILD_DIR]

MODELS_DIR defaults to ../shared/models (the 14 real models), BUILD_DIR to build/release.

1. Ladder bouts per second with 1 and with 2 worker processes (one worker thread
   each), an idle api node beside them, all on this machine: each run is a fresh
   schema, the api node seeds the models, and the rate is the first 120 ladder
   bouts over the time from the first claim to the 120th result (the database's
   own timestamps), so start-up and the ladder's tail are left out. Three runs
   of each, interleaved; medians and the ratio.
2. GET /api/ladder with 1,000 models: one node on SQLite (wrk -t1 -c32) against
   two api nodes on PostgreSQL (wrk -t1 -c16 on each at once, their sum), 10 s
   per run, three runs each, interleaved.
"""
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from server_bench import upload_variants, wrk  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URL = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("SODASUMO_TEST_POSTGRES")
MODELS = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "..", "shared", "models")
BUILD = sys.argv[3] if len(sys.argv) > 3 else os.path.join(ROOT, "build", "release")
SERVER = os.path.join(BUILD, "server", "sodasumo-server")
COUNTED = 120


def psql(url, sql):
    return subprocess.run(["psql", "-qtAX", url, "-c", sql], capture_output=True, text=True, check=True).stdout


def schema_url(schema):
    sep = "&" if "?" in URL else "?"
    return f"{URL}{sep}options=" + urllib.parse.quote(f"-c search_path={schema}")


class node:
    def __init__(self, db, tmp, *args):
        self.port_file = os.path.join(tmp, f"port-{time.monotonic_ns()}")
        self.proc = subprocess.Popen([SERVER, "--listen", "127.0.0.1:0", "--db", db, "--port-file", self.port_file,
                                      "--log-level", "warn", *args], stderr=subprocess.DEVNULL)
        for _ in range(400):
            if os.path.exists(self.port_file) and open(self.port_file).read().strip():
                self.port = int(open(self.port_file).read())
                return
            time.sleep(0.05)
        raise SystemExit("a server did not start")

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(timeout=120)


def ladder_rate(tmp, workers, run):
    schema = f"fleet_bench_{os.getpid()}_{workers}_{run}"
    psql(URL, f"CREATE SCHEMA {schema}")
    db = schema_url(schema)
    nodes = []
    try:
        nodes.append(node(db, tmp, "--role", "api", "--seed-models", MODELS))
        for w in range(workers):
            nodes.append(node(db, tmp, "--role", "worker", "--workers", "1", "--node-name", f"w{w}"))
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            done = int(psql(db, "SELECT count(*) FROM bouts WHERE status = 'done' AND kind IN ('ladder', 'placement')"))
            if done >= COUNTED:
                break
            time.sleep(0.5)
        else:
            raise SystemExit(f"{workers} workers: fewer than {COUNTED} ladder bouts in 300 s")
        first, last = psql(db, f"""
            SELECT (SELECT min(started) FROM bouts WHERE kind IN ('ladder', 'placement')),
                   (SELECT finished FROM bouts WHERE status = 'done' AND kind IN ('ladder', 'placement')
                    ORDER BY finished, id OFFSET {COUNTED - 1} LIMIT 1)""").strip().split("|")
        seconds = float(psql(db, f"SELECT EXTRACT(EPOCH FROM (CAST('{last}' AS timestamptz) - "
                                 f"CAST('{first}' AS timestamptz)))"))
        return COUNTED / seconds
    finally:
        for n in nodes:
            n.stop()
        psql(URL, f"DROP SCHEMA {schema} CASCADE")


def worker_scaling(tmp):
    rates = {1: [], 2: []}
    for run in range(3):
        for workers in (1, 2):
            rates[workers].append(ladder_rate(tmp, workers, run))
    models = len([f for f in os.listdir(MODELS) if f.endswith(".xml")])
    print(f"ladder bouts/s ({models} models in {MODELS}), first {COUNTED} bouts, 3 runs interleaved:")
    for workers, r in rates.items():
        print(f"  {workers} worker process(es): median {statistics.median(r):6.1f} /s   runs {[round(x, 1) for x in r]}")
    print(f"  2 / 1: {statistics.median(rates[2]) / statistics.median(rates[1]):.2f}x")


def ladder_reads(tmp):
    quiet = ("--no-ladder", "--placement-matches", "0", "--upload-quota", "100000", "--costly-per-minute", "1000000")
    lite = node(os.path.join(tmp, "reads.db"), tmp, *quiet)
    schema = f"fleet_reads_{os.getpid()}"
    psql(URL, f"CREATE SCHEMA {schema}")
    apis = []
    try:
        upload_variants(lite.port, 1000)
        apis = [node(schema_url(schema), tmp, "--role", "api", *quiet) for _ in range(2)]
        upload_variants(apis[0].port, 1000)
        single, fleet = [], []
        for _ in range(3):
            single.append(wrk(lite.port, "/api/ladder")[0])
            out = [None, None]

            def one(i):
                out[i] = wrk(apis[i].port, "/api/ladder", 16)[0]

            threads = [threading.Thread(target=one, args=(i,)) for i in range(2)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            fleet.append(out[0] + out[1])
        print("GET /api/ladder, 1,000 models, 10 s runs, 3 each, interleaved:")
        print(f"  1 node, SQLite (wrk -c32):            median {statistics.median(single):8.0f} req/s   runs {[round(x) for x in single]}")
        print(f"  2 api nodes, PostgreSQL (-c16 each):  median {statistics.median(fleet):8.0f} req/s   runs {[round(x) for x in fleet]}")
        print(f"  2 api nodes / 1 SQLite node: {statistics.median(fleet) / statistics.median(single):.2f}x")
    finally:
        lite.stop()
        for n in apis:
            n.stop()
        psql(URL, f"DROP SCHEMA {schema} CASCADE")


if __name__ == "__main__":
    if not URL:
        raise SystemExit(__doc__)
    with tempfile.TemporaryDirectory() as tmp:
        worker_scaling(tmp)
        ladder_reads(tmp)
