#!/usr/bin/env python3
"""Overhead per evaluation of psfc.pso.minimize with a Python batch fitness, next to libpso's
own C++ figure (results/bench-python.md).

The setting of psfc-baseline's "libpso bookkeeping" line: a trivial 30-D objective on
[-100, 100]^30, swarm 40, the library's default options, seeds 1..5, the least of five runs of
this thread's CPU time (and of wall time) divided by the evaluations. Measured:
  C++ fitness      psfc.pso._minimize_builtin(..., "first"): libpso through the binding, no Python in the loop
  numpy x[:, 0]    the same objective as a Python batch fitness
  numpy sum        x.sum(axis=1), a trivial numpy batch function
  psfc-baseline    the tool's own line (build/bin/psfc-baseline functions ..., C++ only)

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench-python.py [--evaluations N ...] [--bin build/bin]
"""
import argparse
import os
import pathlib
import subprocess
import time

import psfc

DIM, SWARM = 30, 40


def least_ns(run, evaluations, repeats=5):
    cpu_ns = wall_ns = float("inf")
    for seed in range(1, repeats + 1):
        c0, w0 = time.thread_time(), time.perf_counter()
        r = run(seed)
        cpu, wall = time.thread_time() - c0, time.perf_counter() - w0
        assert r.evaluations == evaluations, (r.evaluations, evaluations)
        cpu_ns = min(cpu_ns, cpu * 1e9 / r.evaluations)
        wall_ns = min(wall_ns, wall * 1e9 / r.evaluations)
    return cpu_ns, wall_ns


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--evaluations", type=int, nargs="+", default=[20000, 400000])
    ap.add_argument("--bin", default=str(pathlib.Path(__file__).resolve().parents[1] / "build" / "bin"))
    a = ap.parse_args()
    lo, hi, integer = [-100.0] * DIM, [100.0] * DIM, [False] * DIM
    print(f"psfc.pso.minimize overhead: {DIM}-D, swarm {SWARM}, library defaults, least of 5 runs (seeds 1..5)")
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    for n in a.evaluations:
        opts = dict(swarm_size=SWARM, max_evaluations=n)
        cases = [
            ("C++ fitness (binding)", lambda s: psfc.pso._minimize_builtin(lo, hi, integer, "first", seed=s, **opts)),
            ("numpy x[:, 0]", lambda s: psfc.pso.minimize(lo, hi, integer, lambda x: x[:, 0].copy(), seed=s, **opts)),
            ("numpy sum", lambda s: psfc.pso.minimize(lo, hi, integer, lambda x: x.sum(axis=1), seed=s, **opts)),
        ]
        results = {name: least_ns(run, n) for name, run in cases}
        base_cpu = results["C++ fitness (binding)"][0]
        print(f"\n{n} evaluations ({n // SWARM} batches of {SWARM}):")
        for name, (cpu, wall) in results.items():
            extra = "" if name.startswith("C++") else f"   (+{cpu - base_cpu:.1f} ns CPU per evaluation over C++)"
            print(f"  {name:24s} {cpu:8.1f} ns CPU, {wall:8.1f} ns wall per evaluation{extra}")
    tool = pathlib.Path(a.bin) / "psfc-baseline"
    if tool.exists():
        cmd = [str(tool), "functions", "--methods", "libpso", "--functions", "sphere", "--dims", "10",
               "--seeds", "1", "--budget", "1000"]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        line = [l for l in out.splitlines() if "bookkeeping" in l]
        print(f"\npsfc-baseline (C++, {' '.join(cmd[1:])}):\n  {line[-1] if line else out.strip()}")
    print(f"\nload average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
