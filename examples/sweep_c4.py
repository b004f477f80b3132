#!/usr/bin/env python3
"""A sweep of c4 (the weight of the wall term of eq. 5) for bbc3, the corridor situation,
through psfc.run_experiment, plotted with matplotlib.

For each c4, experiments/bbc3.json is run with that weight (and a tiny budget: 10 particles,
6 iterations, so the whole sweep takes seconds); the table found is then judged on bbc3's
fields with equal weights, and its terms are plotted against c4.

    PYTHONPATH=build/python /usr/bin/python3 examples/sweep_c4.py [OUT.png]
"""
import json
import pathlib
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import psfc  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
C4_VALUES = [0.0, 1.0, 5.0, 20.0]


def main(out_png):
    base = json.loads((ROOT / "experiments" / "bbc3.json").read_text())
    fields = [str(ROOT / "experiments" / f) for f in base["fields"]]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for c4 in C4_VALUES:
            e = dict(base, name=f"bbc3-c4-{c4:g}", fields=fields,
                     weights=dict(base["weights"], c4=c4),
                     swarm=dict(base["swarm"], swarm_size=10, max_iterations=6),
                     output={"table": f"{tmp}/t.json", "log": f"{tmp}/log.csv"})
            path = pathlib.Path(tmp) / f"c4-{c4:g}.json"
            path.write_text(json.dumps(e))
            r = psfc.run_experiment(path, seed=1)
            judged = psfc.evaluate(r.table, fields)
            wall = sum(f.wall for f in judged.fields)
            time = sum(f.time for f in judged.fields)
            rows.append((c4, judged.total, wall, time, r.evaluations))
            print(f"c4 = {c4:5g}: fitness (1,1,1,1) {judged.total:.4f}, wall {wall:.4f}, time {time:.4f}, "
                  f"{r.evaluations} evaluations")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", label="fitness, c = (1, 1, 1, 1)")
    ax.plot([r[0] for r in rows], [r[2] for r in rows], "s--", label="wall term (Σ ΔWall²)")
    ax.plot([r[0] for r in rows], [r[3] for r in rows], "^:", label="time term")
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlabel("c4 of the optimisation")
    ax.set_ylabel("on bbc3's 5 fields")
    ax.set_title("bbc3: c4 sweep (10 particles, 6 iterations, seed 1)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_png, dpi=100)
    print(f"wrote {out_png}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "sweep_c4.png")
