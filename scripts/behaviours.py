"""PSFC's first stage (issue 16): the behaviours' own memberships and consequents, tuned on the
training set of experiments/general.json, chosen on its validation set, reported on its test sets.

    scripts/behaviours              protocol, baseline, report
    scripts/behaviours protocol     the candidates, the choice on validation, the test evaluations
    scripts/behaviours baseline     libpso against NLopt and pagmo2's CMA-ES on the continuous behaviour objective
    scripts/behaviours report       results/behaviours.md again from what the steps wrote

The protocol (every choice on validation, the test sets judged once, at the end):
  1. two kinds of candidate, each with swarm seeds 1, 2, 3, all on results/general.json's rules
     and general.json's training fields and objective (tail + 5 per unreached target):
       behaviours  experiments/behaviours.json: the 43 behaviour parameters alone ("bbcs":
                   "none"), a continuous problem, libpso's continuous default (comprehensive
                   learning, von Neumann), 30 particles, 50 iterations;
       joint       the same parameters and all eight bbcs' codes at once, a mixed problem, with
                   general.json's integer settings (sigmoid inertia, ring, mutation 0.05 at the
                   personal best), 30 particles, 50 iterations;
  2. the choice rule, fixed before any run: among the candidates whose validation reach rate is
     at least results/general.json's, the lowest mean eq. 5 fitness on validation; when none
     reaches as often, the highest reach rate (then the lowest mean). The chosen table becomes
     results/behaviours.json;
  3. the chosen table, results/general.json and SFCR on the test set, the unseen family, the test
     set under 5 cm sonar noise, and the 15 hand fields; field06's pictures before and after.

The baseline: `psfc-baseline behaviours` on experiments/behaviours-baseline.json (the same
continuous problem on the 15 hand fields, so that 10 seeds of 6 methods fit in minutes), every
method with the same budget of evaluations (results/behaviours/baseline.json).

Everything it writes is under results/: behaviours.json and behaviours-log.csv, behaviours/ (the
runs, the psfc-eval outputs, the pictures) and behaviours.md.
"""

import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generalise as g  # noqa: E402  (the statistics and the psfc-eval wrapper)

ROOT = g.ROOT
TOOLS = g.TOOLS
EXPERIMENT = os.path.join(ROOT, "experiments", "behaviours.json")
BASELINE = os.path.join(ROOT, "experiments", "behaviours-baseline.json")
GENERAL_TABLE = os.path.join(ROOT, "results", "general.json")
CMAES_SIGMA0_SENSITIVITY = (0.2, 0.1)
OUT = os.path.join(ROOT, "results", "behaviours")
SEEDS = [1, 2, 3]
BASELINE_BUDGET = 1500  # what each protocol run spends: 30 particles x 50 iterations
BASELINE_SEEDS = 10
g.OUT = OUT  # evaluate() writes its outputs under OUT/evals


def log(*words):
    print("scripts/behaviours:", *words, file=sys.stderr, flush=True)


def joint(e):
    e["bbcs"] = "all"
    e["swarm"] = {"velocity": "inertia", "inertia": "sigmoid", "swarm_size": 30, "max_iterations": 50, "topology": "ring",
                  "mutation_probability": 0.05, "mutation_centre": "personal_best"}


KINDS = {"behaviours": lambda e: None, "joint": joint}


def write_candidate(kind, seed):
    """results/behaviours/runs/<kind>-seed-<seed>/experiment.json, relocated beside its table."""
    folder = os.path.join(OUT, "runs", f"{kind}-seed-{seed}")
    os.makedirs(folder, exist_ok=True)
    e = g.load(EXPERIMENT)
    KINDS[kind](e)
    e["seed"] = seed
    e["base"] = os.path.relpath(GENERAL_TABLE, folder)
    e["output"] = {"table": os.path.relpath(os.path.join(folder, "table.json"), ROOT),
                   "log": os.path.relpath(os.path.join(folder, "log.csv"), ROOT)}
    base = os.path.dirname(EXPERIMENT)

    def fix(fields):
        return [f if isinstance(f, dict) else os.path.relpath(os.path.join(base, f), folder) for f in fields]

    e["fields"] = fix(e["fields"])
    for s in e["sets"].values():
        s["fields"] = fix(s["fields"])
    path = os.path.join(folder, "experiment.json")
    g.dump(path, e)
    return path, os.path.join(folder, "table.json")


def choose(candidates, reference):
    """The rule of the module docstring. `candidates`: name -> psfc-eval output on validation."""
    floor = g.reach_rate(reference["fields"])
    eligible = {n: c for n, c in candidates.items() if g.reach_rate(c["fields"]) >= floor}
    if eligible:
        return min(eligible, key=lambda n: (g.mean_fitness(eligible[n]["fields"]), n))
    return max(candidates, key=lambda n: (g.reach_rate(candidates[n]["fields"]), -g.mean_fitness(candidates[n]["fields"]), n))


def write_defaults():
    """results/behaviours/defaults.json: each tunable number's default and search box (the report
    compares the tuned values with them), from the Python module's view of libcdb."""
    sys.path.insert(0, os.path.join(g.BUILD, "python"))
    import psfc
    g.dump(os.path.join(OUT, "defaults.json"),
           {p["name"]: {"default": p["default"], "bounds": [p["lower"], p["upper"]]} for p in psfc.behaviour_parameters()})


def protocol():
    started = time.time()
    write_defaults()
    timing = {}
    reference = g.evaluate(GENERAL_TABLE, EXPERIMENT, "validation", "general")
    sfcr_validation = g.evaluate("sfcr", EXPERIMENT, "validation", "sfcr")
    candidates, tables, experiments = {}, {}, {}
    for kind in KINDS:
        for seed in SEEDS:
            name = f"{kind}-seed-{seed}"
            experiments[name], tables[name] = write_candidate(kind, seed)
            t0 = time.time()
            g.run([os.path.join(TOOLS, "psfc-optimize"), experiments[name], "--quiet"])
            timing[name] = time.time() - t0
            candidates[name] = g.evaluate(tables[name], experiments[name], "validation", name)
    chosen = choose(candidates, reference)
    log("protocol: chosen", chosen, "on validation")
    # The chosen candidate run again with its outputs in results/, so that the provenance's paths
    # (relative to the table's folder) resolve there; the same seed gives the same codes, behaviours
    # and fitness, which is checked.
    chosen_table = os.path.join(ROOT, "results", "behaviours.json")
    g.run([os.path.join(TOOLS, "psfc-optimize"), experiments[chosen], "--quiet", "--output", chosen_table,
           "--log", os.path.join(ROOT, "results", "behaviours-log.csv")])
    again, first = g.load(chosen_table), g.load(tables[chosen])
    for key in ("bbcs", "behaviour_parameters"):
        assert again[key] == first[key], f"the re-run of {chosen} differs in {key}"
    assert again["provenance"]["fitness"] == first["provenance"]["fitness"]

    t0 = time.time()
    for table, name in ((chosen_table, "behaviours"), (GENERAL_TABLE, "general"), ("sfcr", "sfcr")):
        for field_set in ("train", "test", "test_unseen", "hand"):
            g.evaluate(table, EXPERIMENT, field_set, name)
        g.evaluate(table, EXPERIMENT, "test", name, noise=True)
    timing["test_evaluations"] = time.time() - t0

    pictures = os.path.join(OUT, "pictures")
    field06 = os.path.join(ROOT, "experiments", "fields", "field06.json")
    for table, name in ((os.path.join(ROOT, "results", "ffcr.json"), "ffcr"), (GENERAL_TABLE, "general"),
                        (chosen_table, "behaviours")):
        g.run([os.path.join(TOOLS, "psfc-eval"), table, field06, "--pictures", os.path.join(pictures, name)])
    timing["total"] = time.time() - started
    summary = {
        "chosen": chosen,
        "rule": "lowest mean validation fitness among the candidates reaching at least as often as results/general.json",
        "validation": {n: {"reach_rate": g.reach_rate(c["fields"]), "mean_fitness": g.mean_fitness(c["fields"]),
                           "seconds": timing[n]} for n, c in candidates.items()},
        "general_validation": {"reach_rate": g.reach_rate(reference["fields"]),
                               "mean_fitness": g.mean_fitness(reference["fields"])},
        "sfcr_validation": {"reach_rate": g.reach_rate(sfcr_validation["fields"]),
                            "mean_fitness": g.mean_fitness(sfcr_validation["fields"])},
        "timing_s": timing,
    }
    g.dump(os.path.join(OUT, "protocol.json"), summary)


def baseline():
    t0 = time.time()
    command = [os.path.join(TOOLS, "psfc-baseline"), "behaviours", BASELINE, "--budget", str(BASELINE_BUDGET),
               "--seeds", str(BASELINE_SEEDS), "--json"]
    log(" ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in command))
    out = subprocess.run(command, check=True, cwd=ROOT, capture_output=True, text=True).stdout
    result = g.json.loads(out)
    result["experiment"] = os.path.relpath(result["experiment"], ROOT)
    if "CMAES" in result["methods"]:
        # CMA-ES's one setting that matters here, its initial step, at smaller values too: the
        # default (pagmo's 0.5 of each range) is the baseline; these say whether it was unlucky.
        result["cmaes_sigma0_sensitivity"] = {}
        for sigma0 in CMAES_SIGMA0_SENSITIVITY:
            out = subprocess.run(command[:-1] + ["--methods", "CMAES", "--cmaes-sigma0", str(sigma0), "--json"],
                                 check=True, cwd=ROOT, capture_output=True, text=True).stdout
            m = g.json.loads(out)["methods"]["CMAES"]
            result["cmaes_sigma0_sensitivity"][str(sigma0)] = {k: m[k] for k in ("median", "best", "worst")}
    result["seconds"] = time.time() - t0
    g.dump(os.path.join(OUT, "baseline.json"), result)


if __name__ == "__main__":
    steps = sys.argv[1:] or ["protocol", "baseline", "report"]
    for step in steps:
        if step == "protocol":
            protocol()
        elif step == "baseline":
            baseline()
        elif step == "report":
            import behaviours_report
            behaviours_report.write(OUT, ROOT)
        else:
            sys.exit(f"scripts/behaviours: unknown step '{step}' (protocol, baseline, report)")
