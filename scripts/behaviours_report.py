"""results/behaviours.md and its pictures, from what scripts/behaviours wrote under
results/behaviours/ (protocol.json, baseline.json, the psfc-eval outputs in evals/, pictures/)."""

import os
import statistics

import generalise as g
from generalise_report import pct, table_rows, yes


def parameter_changes(root):
    """(name, default, tuned, change as a share of the parameter's range) for all 43 numbers."""
    table = g.load(os.path.join(root, "results", "behaviours.json"))
    tuned = table["behaviour_parameters"]
    defaults = g.load(os.path.join(root, "results", "behaviours", "defaults.json"))
    rows = []
    for name, info in defaults.items():
        group, key = name.split(".", 1)
        if "[" in key:
            array, index = key[:-1].split("[")
            value = tuned[group][array][int(index)]
        else:
            value = tuned[group][key]
        lo, hi = info["bounds"]
        rows.append((name, info["default"], value, (value - info["default"]) / (hi - lo)))
    return rows


def pictures(out, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ordered = sorted(rows, key=lambda r: -abs(r[3]))
    fig, ax = plt.subplots(figsize=(7, 9))
    names = [r[0] for r in ordered][::-1]
    values = [r[3] for r in ordered][::-1]
    ax.barh(names, values, color=["#c0392b" if v < 0 else "#2471a3" for v in values])
    ax.axvline(0, color="black", linewidth=0.8)
    ax.set_xlabel("tuned − default, as a share of the parameter's search range")
    ax.set_title("Behaviour parameters: what the tuning moved")
    ax.tick_params(axis="y", labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "parameter-changes.png"), dpi=110)
    plt.close(fig)


def write(out, root):
    ev = lambda name: g.load(os.path.join(out, "evals", name + ".json"))
    protocol = g.load(os.path.join(out, "protocol.json"))
    baseline_path = os.path.join(out, "baseline.json")
    baseline = g.load(baseline_path) if os.path.exists(baseline_path) else None
    sets = ("test", "test_unseen", "test-noise", "hand", "train")
    b = {s: ev("behaviours-" + s) for s in sets}
    gen = {s: ev("general-" + s) for s in sets}
    sf = {s: ev("sfcr-" + s) for s in sets}
    labels = {"test": "test, training families (400)", "test_unseen": "test, unseen family (pillars, 100)",
              "test-noise": "test with 5 cm sonar noise (400)", "hand": "the 15 hand fields", "train": "training (215)"}
    vs_general = [(labels[s], g.compare(b[s], gen[s])) for s in sets]
    vs_sfcr = [(labels[s], g.compare(b[s], sf[s])) for s in sets]
    c_test_general = vs_general[0][1]
    rows = parameter_changes(root)
    pictures(out, rows)

    hand = b["hand"]["fields"]
    field06 = next(f for f in hand if f["field"] == "field06")
    general_hand = {f["field"]: f for f in gen["hand"]["fields"]}
    unreached = [f["field"] for f in hand if not f["reached"]]
    table = g.load(os.path.join(root, "results", "behaviours.json"))
    prov = table["provenance"]
    stage = prov["stages"][0]
    chosen = protocol["chosen"]

    lines = ["# PSFC's first stage: the behaviours tuned (issue 16)", "",
             "Produced by `scripts/behaviours` (`scripts/behaviours.py`, `scripts/behaviours_report.py`). The table is",
             "`results/behaviours.json`: results/general.json's context rules with the four behaviours'",
             "memberships and consequents tuned, carried in the table's `behaviour_parameters`; psfc-eval, the",
             "controller's loader and the Python module drive them, and a table without that key keeps the default",
             "behaviours. Fitness is eq. 5 with c = 1, 1, 1, 1; reach rate is the share of fields on which every",
             "target is reached. Intervals are 95 %: Wilson for rates, a percentile bootstrap (10,000 resamples,",
             "fixed seed) for means and mean paired differences.", "",
             "## The protocol", "",
             "The fields, sets and objective are `experiments/general.json`'s (training: 200 generated fields of five",
             "families and the 15 hand fields; validation 100; test 400 of the training families and 100 of an unseen",
             "one). Two kinds of candidate, each with swarm seeds 1, 2 and 3, all starting from results/general.json:", "",
             "- **behaviours**: `experiments/behaviours.json`, the 43 behaviour parameters alone (`\"bbcs\": \"none\"`),",
             "  a continuous problem: libpso's continuous default (comprehensive learning, von Neumann), 30 particles,",
             "  50 iterations;",
             "- **joint**: the same parameters and all eight bbcs' 100 codes at once, a mixed integer/continuous",
             "  problem, with general.json's integer settings (sigmoid inertia, ring, mutation 0.05 at the personal",
             "  best), 30 particles, 50 iterations.", "",
             "A point of the box that fails `BehaviourParams::validate()` is repaired, not penalised",
             "(`BehaviourParams::repaired`: clamp to the box, sort out-of-order breakpoint pairs, keep a",
             f"{0.01} gap; a valid point is unchanged), so no evaluation is wasted.", "",
             "The choice rule, fixed before any run: among the candidates whose validation reach rate is at least",
             "results/general.json's, the lowest mean validation fitness; if none, the highest reach rate.", "",
             "| candidate | validation reach | validation mean fitness | run time [s] |", "|---|---|---:|---:|"]
    gv = protocol["general_validation"]
    sv = protocol["sfcr_validation"]
    lines.append(f"| results/general.json (the base) | {pct(gv['reach_rate'])} | {gv['mean_fitness']:.3f} | |")
    lines.append(f"| SFCR | {pct(sv['reach_rate'])} | {sv['mean_fitness']:.3f} | |")
    for name, v in protocol["validation"].items():
        mark = " **(chosen)**" if name == chosen else ""
        lines.append(f"| {name}{mark} | {pct(v['reach_rate'])} | {v['mean_fitness']:.3f} | {v['seconds']:.0f} |")
    lines += ["", f"Chosen: **{chosen}**. The protocol step took {protocol['timing_s']['total'] / 60:.1f} minutes on this 2-core machine.",
              "",
              "## The test sets, judged once", "",
              "Against results/general.json (the same rules with the default behaviours):", ""]
    lines += table_rows(vs_general, "tuned", "general")
    lines += ["", "Against SFCR:", ""]
    lines += table_rows(vs_sfcr, "tuned", "SFCR")
    ratio = c_test_general["fitness_ratio"]
    reach_ok = c_test_general["ffcr"]["reach_rate"] >= c_test_general["sfcr"]["reach_rate"]
    lines += ["", "## Targets", "",
              f"- field06 reached: {yes(field06['reached'])} (fitness {field06['fitness']:.3f}; general.json "
              f"{general_hand['field06']['fitness']:.3f}, {'reached' if general_hand['field06']['reached'] else 'not reached'}).",
              f"- every one of the 15 hand fields reached: {yes(not unreached)}"
              + (f" (not reached: {', '.join(unreached)})." if unreached else "."),
              f"- test mean fitness ≤ 0.90 × results/general.json's with a reach rate no lower: {yes(ratio <= 0.9 and reach_ok)} "
              f"(ratio {ratio:.3f}; reach {pct(c_test_general['ffcr']['reach_rate'])} against {pct(c_test_general['sfcr']['reach_rate'])}).",
              ]
    if baseline:
        lines.append(f"- libpso's median at or below the best baseline's at equal budget over {baseline['seeds']} seeds: "
                     f"{yes(baseline.get('libpso_median_at_or_below_best_baseline', False))} (see below).")
    joint = {n: v for n, v in protocol["validation"].items() if n.startswith("joint")}
    joint_stuck = all(abs(v["mean_fitness"] - gv["mean_fitness"]) < 1e-12 for v in joint.values())
    tf, gf = b["test"]["fields"], gen["test"]["fields"]
    name_fit = lambda f: f"{f['field']} {f['fitness']:.1f}"
    diffs = [x["fitness"] - y["fitness"] for x, y in zip(tf, gf)]
    worst = sorted(range(len(gf)), key=lambda i: -gf[i]["fitness"])[:2]
    rest = [d for i, d in enumerate(diffs) if i not in worst]
    reach_gap = round((c_test_general["sfcr"]["reach_rate"] - c_test_general["ffcr"]["reach_rate"]) * len(tf))
    worst_general = ", ".join(name_fit(gf[i]) for i in worst)
    worst_tuned = ", ".join(f"{tf[i]['fitness']:.1f}" for i in worst)
    lines += ["", "## What the figures say", "",
              f"- The tuned behaviours lower the test mean by {100 * (1 - ratio):.0f} % against results/general.json. The tail",
              f"  accounts for part of it: general.json's two worst fields ({worst_general}, runaway",
              f"  collisions) score {worst_tuned} tuned; without them the mean paired difference is still",
              f"  {statistics.fmean(rest):+.3f}, and the median one is {statistics.median(diffs):+.3f}. Collisions per field: "
              f"{statistics.fmean(f['coll'] for f in tf):.2f} tuned, {statistics.fmean(f['coll'] for f in gf):.2f} general.json.",
              f"- The reach rate is {pct(c_test_general['ffcr']['reach_rate'])} against "
              f"{pct(c_test_general['sfcr']['reach_rate'])}: {reach_gap} fields of {len(tf)} fewer, inside both",
              "  intervals, but the target asks for no lower, so it is reported as missed.",
              "- field06: the issue's picture is of results/ffcr.json (the paper's bbc-by-bbc reproduction), which passes",
              "  the target; results/general.json already reaches it with the default behaviours, and the tuned table",
              "  reaches it sooner. field10 (the U-shaped trap) is reached by results/ffcr.json, whose rules were",
              "  trained on the hand fields alone, but not by SFCR, general.json or the tuned table: tuning the",
              "  behaviours on general.json's rules lowers its fitness (3.79 to 1.53, no collision) without escaping the trap.",
              ]
    if joint_stuck:
        lines += ["- The joint candidates never beat their base in 1,500 evaluations (their validation figures are the",
                  "  base's): with general.json's integer settings every particle mutates about 5 of its 100 codes per",
                  "  iteration, and a random change of 5 codes of a good table is almost always worse. A joint stage",
                  "  needs a lower mutation rate or a start from the tuned behaviours; neither was tried, because the",
                  "  choice of candidates was fixed before the runs and the test set has now been seen."]
    lines += ["- Not tried, for the same reason: more evaluations per run, and tuning a subset (the goal behaviour",
              "  alone)."]
    lines += ["", "## field06, before and after", "",
              "The paper's reproduction (results/ffcr.json, default behaviours), results/general.json (default",
              "behaviours) and the tuned table, each on field06 (`psfc-eval TABLE experiments/fields/field06.json --pictures DIR`):", "",
              "| ffcr.json | general.json | tuned |", "|---|---|---|",
              "| ![](behaviours/pictures/ffcr/field06-path.png) | ![](behaviours/pictures/general/field06-path.png) | ![](behaviours/pictures/behaviours/field06-path.png) |",
              "| ![](behaviours/pictures/ffcr/field06-weights.png) | ![](behaviours/pictures/general/field06-weights.png) | ![](behaviours/pictures/behaviours/field06-weights.png) |",
              "", "## The hand fields", "", "| field | tuned | reached | general.json | reached |", "|---|---:|---|---:|---|"]
    for f in hand:
        o = general_hand[f["field"]]
        lines.append(f"| {f['field']} | {f['fitness']:.4f} | {'yes' if f['reached'] else 'no'} | {o['fitness']:.4f} | {'yes' if o['reached'] else 'no'} |")
    lines += ["", "## The tuned parameters beside the defaults", "",
              f"The chosen stage tuned {len(stage.get('behaviours', {}))} parameters "
              f"({stage['evaluations']} evaluations, objective {stage['base_objective']:.3f} → {stage['objective']:.3f} on training).",
              "Sorted by how far each moved, as a share of its search range:", "",
              "![Parameter changes](behaviours/parameter-changes.png)", "",
              "| parameter | default | tuned | change / range |", "|---|---:|---:|---:|"]
    for name, default, value, change in sorted(rows, key=lambda r: -abs(r[3])):
        lines.append(f"| {name} | {default:.4g} | {value:.4g} | {change:+.3f} |")
    if baseline:
        cmaes = "CMAES" in baseline["methods"]
        lines += ["", "## libpso against NLopt" + (" and pagmo2's CMA-ES" if cmaes else "") + " at equal budget", "",
                  f"`psfc-baseline behaviours experiments/behaviours-baseline.json --budget {baseline['budget']} --seeds {baseline['seeds']} --json`:",
                  f"the same continuous problem ({baseline['parameters']} parameters, repaired) on the {baseline['fields']} hand fields",
                  f"(base objective {baseline['base_objective']:.3f}), {baseline['budget']} evaluations per run, seeds {baseline['first_seed']}..{baseline['first_seed'] + baseline['seeds'] - 1}.",
                  "libpso runs the experiment's swarm (particle 0 is the base); NLopt starts from the base where",
                  "the method takes a start point" + (
                      f"; CMA-ES (pagmo2, its default learning rates, initial step {baseline['cmaes_sigma0']:g} of each range, "
                      "population 4 + floor(3 ln n), the box enforced, tolerance exits off) starts from a first population "
                      "of the base and uniform points, its search centred on their best" if cmaes else "") +
                  f". It took {baseline['seconds']:.0f} s.", "",
                  "| method | median | best | worst |", "|---|---:|---:|---:|"]
        for name, m in sorted(baseline["methods"].items(), key=lambda kv: kv[1]["median"]):
            lines.append(f"| {name} | {m['median']:.3f} | {m['best']:.3f} | {m['worst']:.3f} |")
        if "best_baseline" in baseline:
            best = baseline["methods"][baseline["best_baseline"]]["median"]
            ours = baseline["methods"]["libpso"]["median"]
            lines += ["", f"Best baseline by median: {baseline['best_baseline']}; libpso's median is "
                      f"{'at or below' if baseline['libpso_median_at_or_below_best_baseline'] else 'above'} it "
                      f"({ours:.3f} against {best:.3f}, {100 * (ours / best - 1):+.1f} %)."]
        if baseline.get("cmaes_sigma0_sensitivity"):
            runs = ", ".join(f"{sigma0}: {m['median']:.3f}" for sigma0, m in baseline["cmaes_sigma0_sensitivity"].items())
            lines += ["", f"CMA-ES with a smaller initial step, same seeds and budget (`--cmaes-sigma0`), median: {runs}; "
                      f"the default {baseline['cmaes_sigma0']:g} is the one in the table."]
    lines += ["", "## Reproduce", "", "    scripts/behaviours            # protocol, baseline, report",
              "    scripts/behaviours report     # this page again from the committed outputs", ""]
    path = os.path.join(root, "results", "behaviours.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)
