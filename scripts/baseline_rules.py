#!/usr/bin/env python3
"""Writes results/baseline-rules.md from `psfc-baseline rules --json` outputs (scripts/baseline-rules).

Usage: baseline_rules.py NOTES.md RUN.json... (NOTES.md, hand-written, is appended as it is)."""
import json
import statistics
import sys

NLOPT = ["GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L"]


def fmt(v, pattern="{:.6f}"):
    return "n/a" if v is None else pattern.format(v)


def targets(run):
    """The issue's targets for one experiment, as a list of lines."""
    methods = {m["method"]: m for m in run["methods"]}
    d = methods.get("default")
    if d is None:
        return []
    out = []
    if "optimum" in run and d["success_rate"] is not None:
        ok = d["success_rate"] >= 0.9
        out.append("default reaches the exhaustive optimum in {:.0f} of {} seeds within {} distinct evaluations: "
                   "target >= 9 of 10 **{}**".format(d["success_rate"] * len(d["runs"]), len(d["runs"]),
                                                     run["budget"], "met" if ok else "missed"))
    others = [m for m in NLOPT + ["random"] if m in methods]
    if others:
        beaten = [m for m in others if d["median"] < methods[m]["median"]]
        tied = [m for m in others if d["median"] == methods[m]["median"]]
        out.append("default median {:.6f} below the median of {} of {} NLopt / random methods{} ({}){}".format(
            d["median"], len(beaten), len(others), ", equal to {}".format(", ".join(tied)) if tied else "", ", ".join(
                "{} {:.6f}".format(m, methods[m]["median"]) for m in others),
            "" if "optimum" in run else ": target all **{}**".format("met" if len(beaten) == len(others) else "missed")))
    best_variant = min((m for m in run["methods"] if m["method"].startswith("pso:")), key=lambda m: m["median"],
                       default=None)
    if best_variant and best_variant["median"] < d["median"]:
        out.append("a variant has a lower median than the default: {} {:.6f}".format(best_variant["method"],
                                                                                 best_variant["median"]))
    return out


def main():
    notes = open(sys.argv[1]).read()
    runs = [json.load(open(p)) for p in sys.argv[2:]]
    print("# How good is the rule search? (issue 6)\n")
    print("`psfc-baseline rules` on each single-bbc experiment's own objective (the one psfc-optimize "
          "minimises), every method at the same budget of distinct evaluations, seeds as listed; each "
          "run's first evaluation is the base (SFCR) codes. Regenerate with `scripts/baseline-rules`; "
          "the JSON behind each table is in `results/baseline-rules/`.\n")
    for run in runs:
        p = run["provenance"]
        seeds = run["seeds"]
        print("## bbc{} ({}, {} codes, seeds {}..{})\n".format(run["bbc"], run["experiment"], run["dimension"],
                                                             seeds[0], seeds[-1]))
        print("`{}`  \ncommit `{}`, {}, {} threads, {} cores, load {} at start; {:.0f} s, objective scored {} "
              "times.\n".format(p["command"], p["git_commit"][:12], p["date"], p["threads"] or "all",
                                p["machine"]["cores"],
                                " / ".join("{:.2f}".format(x) for x in p["machine"]["load_average_1_5_15_min_at_start"]),
                                run["seconds"], run["objective_evaluations"]))
        print("Base (SFCR) objective {:.6f}.".format(run["base_fitness"]), end=" ")
        if "optimum" in run:
            o = run["optimum"]
            print("Exhaustive optimum {:.6f}, shared by {} of {} vectors ({:.1f} s); the first:\n".format(
                o["fitness"], o["count"], o["evaluated"], o["seconds"]))
            for rule in o["rules"]:
                print("- {}".format(rule))
            print()
        else:
            print("3^{} vectors: no enumeration, success rates n/a.\n".format(run["dimension"]))
        print("Budget {} distinct evaluations, seeds {}..{}.\n".format(run["budget"], seeds[0], seeds[-1]))
        print("| method | median | best | success rate | median evals to optimum | median evals used |")
        print("|---|---:|---:|---:|---:|---:|")
        for m in run["methods"]:
            name = m["method"] + (" (deterministic)" if m.get("deterministic") else "")
            print("| {} | {} | {} | {} | {} | {:.0f} |".format(
                name, fmt(m["median"]), fmt(m["best"]), fmt(m["success_rate"], "{:.0%}"),
                fmt(m["median_evals_to_optimum"], "{:.0f}"), m["median_evaluations"]))
        print()
        for line in targets(run):
            print("- " + line)
        print()
    pooled(runs)
    print(notes)


def pooled(runs):
    """Per experiment run on more than one seed range: every shared method over all its seeds."""
    groups = {}
    for run in runs:
        groups.setdefault(run["experiment"], []).append(run)
    for experiment, group in groups.items():
        if len(group) < 2:
            continue
        names = [m["method"] for m in group[0]["methods"]
                 if all(any(x["method"] == m["method"] for x in r["methods"]) for r in group[1:])]
        seeds = sorted(s for r in group for s in r["seeds"])
        best_seen = min(x["best"] for r in group for m in r["methods"] for x in m["runs"])
        print("## {} pooled over seeds {}..{} ({} runs per method)\n".format(experiment, seeds[0], seeds[-1],
                                                                           len(seeds)))
        print("Every method that ran on all of its seed ranges; \"at the best\": runs ending at the lowest "
              "value any run found, {:.6f}.\n".format(best_seen))
        print("| method | median | mean | best | at the best |")
        print("|---|---:|---:|---:|---:|")
        for name in names:
            values = [x["best"] for r in group for m in r["methods"] if m["method"] == name for x in m["runs"]]
            print("| {} | {:.6f} | {:.6f} | {:.6f} | {} of {} |".format(
                name, statistics.median(values), sum(values) / len(values), min(values),
                sum(1 for v in values if v <= best_seen), len(values)))
        print()


if __name__ == "__main__":
    main()
