"""The generalisation protocol of experiments/general.json: train / validation / test.

    scripts/generalise              protocol, table2, report (the time it took: results/generalisation.md)
    scripts/generalise objectives   which training objective generalises better, on validation
    scripts/generalise table2       Table II's fine-tuning stage (experiments/general-table2.json)
    scripts/generalise report       the report again from the committed runs

The protocol (every choice on validation, the test sets judged once, at the end):
  1. train experiments/general.json with swarm seeds 1, 2, 3 (all eight bbcs' codes at once, on
     its training fields: 200 generated of five families, sparse and cluttered, and the 15 hand
     fields);
  2. choose among them on the validation set by the rule below; the chosen table becomes
     results/general.json;
  3. judge the chosen table and SFCR on the test set (the training families, seeds never seen)
     and on the unseen family (pillars, never in training), without and with sonar noise, and
     on the 15 hand fields (Table II);
  4. the learning curve: train on 20, 50, 100, 200, 400, 800 generated fields (the 15 hand fields
     with each) at one evaluation budget, judged on their own training fields and on the test set.
  5. (table2) Table II's target, worse than SFCR on no hand field, is met by a documented
     fine-tuning stage: results/general.json continued on its own training set and objective with
     the hand fields protected against SFCR (results/general-table2.json); the test sets judge
     it too.

The choice rule, fixed before any run: among the candidates whose validation reach rate (fields
with every target reached) is at least SFCR's, the lowest mean eq. 5 fitness on validation
(c = 1, 1, 1, 1); when none reaches as often as SFCR, the highest reach rate.

Everything it writes is under results/: general.json and general-log.csv, the runs and the
psfc-eval outputs in generalisation/, and generalisation.md with its pictures.
"""

import copy
import json
import math
import os
import random
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("PSFC_BUILD_DIR", os.path.join(ROOT, "build"))
TOOLS = os.path.join(BUILD, "bin")
GENERAL = os.path.join(ROOT, "experiments", "general.json")
OUT = os.path.join(ROOT, "results", "generalisation")
NOISE_STD_M = 0.05  # the robustness check: 5 cm per echo
SEEDS = [1, 2, 3]
CURVE_SIZES = [20, 50, 100, 200, 400, 800]
CURVE_BUDGET = 1200  # distinct evaluations per learning-curve run
TRAIN_FAMILIES = ["office", "corridor", "rooms", "u_trap", "tour"]

# The objectives compared on validation (scripts/generalise objectives), each with seed 1.
OBJECTIVES = {
    "sum": {"objective": {"aggregate": "sum"}},
    "unreached-2": {"objective": {"aggregate": "sum", "unreached_penalty": 2}},
    "unreached-5": {"objective": {"aggregate": "sum", "unreached_penalty": 5}},
    "tail": {"objective": {"aggregate": "tail", "tail_fraction": 0.1, "tail_weight": 1}},
    "tail-unreached-5": {"objective": {"aggregate": "tail", "tail_fraction": 0.1, "tail_weight": 1, "unreached_penalty": 5}},
    "unreached-5-protect-hand": {"objective": {"aggregate": "sum", "unreached_penalty": 5}, "protect_hand": True},
}


def log(*words):
    print("scripts/generalise:", *words, file=sys.stderr, flush=True)


def run(command):
    log(" ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in command))
    subprocess.run(command, check=True, cwd=ROOT)


def load(path):
    with open(path) as f:
        return json.load(f)


def dump(path, value):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        json.dump(value, f, indent=1)
        f.write("\n")
    os.replace(path + ".tmp", path)


# --- experiments derived from general.json -------------------------------------------------


def relocated(experiment, folder):
    """The experiment with its field files relative to `folder` (it is written there)."""
    e = copy.deepcopy(experiment)
    base = os.path.dirname(GENERAL)

    def fix(fields):
        return [f if isinstance(f, dict) else os.path.relpath(os.path.join(base, f), folder) for f in fields]

    e["fields"] = fix(e["fields"])
    for s in e.get("sets", {}).values():
        s["fields"] = fix(s["fields"])
    if "fields" in e.get("protect", {}):
        e["protect"]["fields"] = fix(e["protect"]["fields"])
    return e


def write_run(name, change):
    """results/generalisation/runs/<name>/experiment.json: general.json changed by `change`."""
    folder = os.path.join(OUT, "runs", name)
    os.makedirs(folder, exist_ok=True)
    e = load(GENERAL)
    change(e)
    e["output"] = {"table": os.path.relpath(os.path.join(folder, "table.json"), ROOT),
                   "log": os.path.relpath(os.path.join(folder, "log.csv"), ROOT)}
    e = relocated(e, folder)
    path = os.path.join(folder, "experiment.json")
    dump(path, e)
    return path


def optimize(experiment, seed=None):
    command = [os.path.join(TOOLS, "psfc-optimize"), experiment, "--quiet"]
    if seed is not None:
        command += ["--seed", str(seed)]
    started = time.time()
    run(command)
    return time.time() - started


def evaluate(table, experiment, field_set, name, noise=False):
    """psfc-eval TABLE --experiment E --set S --json into evals/<name>-<set>[-noise].json."""
    path = os.path.join(OUT, "evals", f"{name}-{field_set}{'-noise' if noise else ''}.json")
    command = [os.path.join(TOOLS, "psfc-eval"), table, "--experiment", experiment, "--set", field_set, "--json"]
    if noise:
        command += ["--noise", str(NOISE_STD_M), "--noise-seed", "1"]
    log(" ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in command))
    out = subprocess.run(command, check=True, cwd=ROOT, capture_output=True, text=True).stdout
    result = json.loads(out)
    dump(path, result)
    return result


# --- statistics --------------------------------------------------------------------------


def family_of(field):
    name = field["field"]
    return name.split("-s")[0] if "-s" in name else "hand"


def reach_rate(fields):
    return sum(f["reached"] for f in fields) / len(fields)


def mean_fitness(fields):
    return statistics.fmean(f["fitness"] for f in fields)


def wilson(successes, n, z=1.959963984540054):
    """95 % Wilson score interval of a rate."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (centre - half, centre + half)


def bootstrap_mean(values, resamples=10000, seed=1):
    """95 % percentile bootstrap interval of a mean (the same resamples for the same input)."""
    rng = random.Random(seed)
    n = len(values)
    means = sorted(statistics.fmean(rng.choices(values, k=n)) for _ in range(resamples))
    return (means[int(0.025 * resamples)], means[int(0.975 * resamples) - 1])


def compare(ffcr, sfcr):
    """Paired figures of two psfc-eval outputs on the same fields."""
    a, b = ffcr["fields"], sfcr["fields"]
    assert [f["field"] for f in a] == [f["field"] for f in b]
    diff = [x["fitness"] - y["fitness"] for x, y in zip(a, b)]
    reach_diff = [int(x["reached"]) - int(y["reached"]) for x, y in zip(a, b)]
    n = len(a)
    out = {"fields": n}
    for label, fields in (("ffcr", a), ("sfcr", b)):
        k = sum(f["reached"] for f in fields)
        out[label] = {"reach_rate": k / n, "reach_ci": wilson(k, n), "mean_fitness": mean_fitness(fields),
                      "mean_fitness_ci": bootstrap_mean([f["fitness"] for f in fields]),
                      "terms": {t: statistics.fmean(f[t] for f in fields) for t in ("time", "way", "coll", "wall")}}
    out["wins"] = sum(d < 0 for d in diff)
    out["ties"] = sum(d == 0 for d in diff)
    out["losses"] = sum(d > 0 for d in diff)
    out["mean_difference"] = statistics.fmean(diff)
    out["mean_difference_ci"] = bootstrap_mean(diff)
    out["reach_difference_ci"] = bootstrap_mean(reach_diff, seed=2)
    out["fitness_ratio"] = out["ffcr"]["mean_fitness"] / out["sfcr"]["mean_fitness"]
    out["targets"] = {
        "reach_plus_5pp": out["ffcr"]["reach_rate"] >= out["sfcr"]["reach_rate"] + 0.05,
        "fitness_at_most_0.85": out["fitness_ratio"] <= 0.85,
        "difference_ci_below_0": out["mean_difference_ci"][1] < 0,
    }
    return out


def by_family(ffcr, sfcr):
    families = sorted({family_of(f) for f in ffcr["fields"]})
    rows = {}
    for fam in families:
        pick = lambda r: {"fields": [f for f in r["fields"] if family_of(f) == fam]}
        rows[fam] = compare(pick(ffcr), pick(sfcr))
    return rows


def choose(candidates, sfcr_validation):
    """The rule of the module docstring. `candidates`: name -> psfc-eval output on validation."""
    sfcr_reach = reach_rate(sfcr_validation["fields"])
    eligible = {n: c for n, c in candidates.items() if reach_rate(c["fields"]) >= sfcr_reach}
    if eligible:
        return min(eligible, key=lambda n: (mean_fitness(eligible[n]["fields"]), n))
    return max(candidates, key=lambda n: (reach_rate(candidates[n]["fields"]), n))


# --- the steps ---------------------------------------------------------------------------


def objectives():
    """Each training objective once (seed 1), judged on validation."""
    sfcr = evaluate("sfcr", GENERAL, "validation", "sfcr")
    summary = {"rule": "lowest mean validation fitness among those reaching at least as often as SFCR",
               "sfcr": {"reach_rate": reach_rate(sfcr["fields"]), "mean_fitness": mean_fitness(sfcr["fields"])},
               "variants": {}}
    results = {}
    for name, variant in OBJECTIVES.items():
        def change(e, variant=variant):
            e["objective"] = variant["objective"]
            if variant.get("protect_hand"):
                e["protect"] = {"penalty": 100, "fields": e["sets"]["hand"]["fields"]}
        experiment = write_run("objective-" + name, change)
        seconds = optimize(experiment)
        table = os.path.join(OUT, "runs", "objective-" + name, "table.json")
        results[name] = evaluate(table, experiment, "validation", "objective-" + name)
        hand = evaluate(table, experiment, "hand", "objective-" + name)
        sfcr_hand = evaluate("sfcr", experiment, "hand", "sfcr")
        pair = compare(hand, sfcr_hand)
        summary["variants"][name] = {"objective": variant["objective"], "protect_hand": bool(variant.get("protect_hand")),
                                     "reach_rate": reach_rate(results[name]["fields"]),
                                     "mean_fitness": mean_fitness(results[name]["fields"]),
                                     "hand_wins": pair["wins"], "hand_losses": pair["losses"], "seconds": seconds}
    summary["chosen"] = choose(results, sfcr)
    dump(os.path.join(OUT, "objectives.json"), summary)
    log("objectives: chosen", summary["chosen"])


def protocol():
    started = time.time()
    timing = {}
    sfcr_validation = evaluate("sfcr", GENERAL, "validation", "sfcr")
    candidates, tables = {}, {}
    for seed in SEEDS:
        # Beside results/general.json, so that the chosen one is copied with its provenance
        # (paths relative to the table's folder) exactly as psfc-optimize writes it there.
        name = f"seed-{seed}"
        tables[name] = os.path.join(ROOT, "results", f"general-seed-{seed}.json")
        started_seed = time.time()
        run([os.path.join(TOOLS, "psfc-optimize"), GENERAL, "--quiet", "--seed", str(seed),
             "--output", tables[name], "--log", os.path.join(ROOT, "results", f"general-seed-{seed}-log.csv")])
        timing[name] = time.time() - started_seed
        candidates[name] = evaluate(tables[name], GENERAL, "validation", name)
    chosen = choose(candidates, sfcr_validation)
    log("protocol: chosen", chosen, "on validation")
    seed = int(chosen.split("-")[1])
    general = os.path.join(ROOT, "results", "general.json")
    for suffix in (".json", "-log.csv"):
        with open(os.path.join(ROOT, "results", f"general-seed-{seed}{suffix}"), "rb") as f:
            data = f.read()
        with open(os.path.join(ROOT, "results", f"general{suffix}") + ".tmp", "wb") as f:
            f.write(data)
        os.replace(os.path.join(ROOT, "results", f"general{suffix}") + ".tmp", os.path.join(ROOT, "results", f"general{suffix}"))

    t0 = time.time()
    evals = {}
    for table, name in ((general, "general"), ("sfcr", "sfcr")):
        for field_set in ("train", "test", "test_unseen", "hand"):
            evals[(name, field_set, False)] = evaluate(table, GENERAL, field_set, name)
        for field_set in ("test", "test_unseen"):
            evals[(name, field_set, True)] = evaluate(table, GENERAL, field_set, name, noise=True)
    timing["test_evaluations"] = time.time() - t0

    t0 = time.time()
    curve = []
    for size in CURVE_SIZES:
        per_set = size // (2 * len(TRAIN_FAMILIES))  # each family has a sparse and a cluttered set

        def change(e, per_set=per_set):
            e["fields"] = [f if not isinstance(f, dict) else dict(f, count=per_set) for f in e["fields"]]
            e["swarm"]["max_evaluations"] = CURVE_BUDGET
            e["swarm"]["max_iterations"] = 1000
            e["sets"]["own"] = {"fields": e["fields"], "weights": e["weights"]}

        name = f"curve-{size}"
        experiment = write_run(name, change)
        seconds = optimize(experiment)
        table = os.path.join(OUT, "runs", name, "table.json")
        own = evaluate(table, experiment, "own", name)
        test = evaluate(table, experiment, "test", name)
        curve.append({"generated_fields": size, "training_fields": len(own["fields"]), "seconds": seconds,
                      "train_reach_rate": reach_rate(own["fields"]), "train_mean_fitness": mean_fitness(own["fields"]),
                      "test_reach_rate": reach_rate(test["fields"]), "test_mean_fitness": mean_fitness(test["fields"])})
    timing["learning_curve"] = time.time() - t0
    timing["total"] = time.time() - started

    summary = {
        "chosen": chosen,
        "validation": {n: {"reach_rate": reach_rate(c["fields"]), "mean_fitness": mean_fitness(c["fields"])}
                       for n, c in candidates.items()},
        "sfcr_validation": {"reach_rate": reach_rate(sfcr_validation["fields"]),
                            "mean_fitness": mean_fitness(sfcr_validation["fields"])},
        "curve": curve,
        "timing_s": timing,
    }
    dump(os.path.join(OUT, "protocol.json"), summary)


def table2():
    """Table II's fine-tuning stage: experiments/general-table2.json continues results/general.json
    on the same training set and objective, the hand fields protected against SFCR; the result is
    judged on the hand fields and, as the issue asks of a fine-tuned table, on the test sets too."""
    started = time.time()
    experiment = os.path.join(ROOT, "experiments", "general-table2.json")
    run([os.path.join(TOOLS, "psfc-optimize"), experiment, "--quiet"])
    table = os.path.join(ROOT, "results", "general-table2.json")
    for field_set in ("train", "test", "test_unseen", "hand"):
        evaluate(table, experiment, field_set, "general-table2")
    for field_set in ("test", "test_unseen"):
        evaluate(table, experiment, field_set, "general-table2", noise=True)
    dump(os.path.join(OUT, "table2.json"), {"seconds": time.time() - started})


if __name__ == "__main__":
    steps = sys.argv[1:] or ["protocol", "table2", "report"]
    for step in steps:
        if step == "objectives":
            objectives()
        elif step == "protocol":
            protocol()
        elif step == "table2":
            table2()
        elif step == "report":
            import generalise_report
            generalise_report.write(OUT, ROOT)
        else:
            sys.exit(f"scripts/generalise: unknown step '{step}' (objectives, protocol, table2, report)")
