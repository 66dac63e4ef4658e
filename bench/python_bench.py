#!/usr/bin/env python3
"""Benchmarks of the Python module (docs/evolve.md, issue 15).

1. Batch scaling: sodasumo.bouts(pairs, threads=2) against threads=1 on the same
   16 bouts of daintywalker-carefulslug (classic, 60 s, as saved), rounds
   alternating so both see the same machine; medians and their ratio.
2. Python overhead per bout: sodasumo.bout() on that pair and settings against
   soda_bench's bout/daintywalker-carefulslug/broad_phase (the same run_bout)
   from the same build, alternating rounds; medians and the overhead in %. Both
   must run the same kernels (SODASUMO_VECTOR_KERNELS=baseline times the SSE2
   path in both).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py --build build/release

Needs the real models (SODA_SHARED_MODELS, default ../shared/models) and a build
with both the module and soda_bench (Release: cmake --preset release
-DSODA_BUILD_PYTHON=ON; cmake --build --preset release --target sodasumo_python soda_bench).
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import time

import sodasumo

ROOT = pathlib.Path(__file__).resolve().parents[1]
SETTINGS = dict(ruleset="classic", seconds=60, left="as-saved", right="as-saved")


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def cpp_bout_ms(bench):
    out = subprocess.run([bench, "--benchmark_filter=^bout/daintywalker-carefulslug/broad_phase$",
                          "--benchmark_format=json", "--benchmark_min_time=1"],
                         check=True, capture_output=True, text=True).stdout
    report = json.loads(out)
    # Both sides choose their kernels alike (SODASUMO_VECTOR_KERNELS included);
    # a figure from two different paths would time the kernels, not the module.
    kernels = report["context"]["vector_kernels"]
    if kernels != sodasumo.vector_kernels():
        raise SystemExit(f"soda_bench runs {kernels} kernels, the module {sodasumo.vector_kernels()}")
    b = report["benchmarks"][0]
    assert b["time_unit"] == "ms"
    return b["real_time"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(ROOT / "build" / "release"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--batch", type=int, default=16)
    a = ap.parse_args()
    models = pathlib.Path(os.environ.get("SODA_SHARED_MODELS", ROOT.parent / "shared" / "models"))
    dainty = sodasumo.load(models / "daintywalker.xml")
    slug = sodasumo.load(models / "carefulslug.xml")
    pairs = [(dainty, slug)] * a.batch

    one, two = [], []
    for _ in range(a.rounds):
        one.append(timed(lambda: sodasumo.bouts(pairs, threads=1, **SETTINGS)))
        two.append(timed(lambda: sodasumo.bouts(pairs, threads=2, **SETTINGS)))
    m1, m2 = statistics.median(one), statistics.median(two)
    print(f"bouts x{a.batch}: threads=1 median {m1 * 1000:.1f} ms, threads=2 median {m2 * 1000:.1f} ms, "
          f"speed-up {m1 / m2:.2f}x (rounds {a.rounds}, {os.cpu_count()} CPUs)")

    bench = pathlib.Path(a.build) / "bench" / "soda_bench"
    if not bench.exists():
        print(f"no soda_bench at {bench}; skipping the overhead figure")
        return
    cpp, py = [], []
    n = max(1, int(1.0 / max(timed(lambda: sodasumo.bout(dainty, slug, **SETTINGS)), 1e-4)))
    for _ in range(a.rounds):
        cpp.append(cpp_bout_ms(str(bench)))
        py.append(timed(lambda: [sodasumo.bout(dainty, slug, **SETTINGS) for _ in range(n)]) / n * 1000)
    mc, mp = statistics.median(cpp), statistics.median(py)
    print(f"one bout daintywalker-carefulslug: soda_bench median {mc:.3f} ms, sodasumo.bout median {mp:.3f} ms, "
          f"overhead {(mp / mc - 1) * 100:+.1f}% (rounds {a.rounds}, {n} bouts per Python round, "
          f"{sodasumo.vector_kernels()} kernels)")


if __name__ == "__main__":
    main()
