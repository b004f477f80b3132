"""results/generalisation.md and its pictures, from what scripts/generalise wrote under
results/generalisation/ (the psfc-eval outputs in evals/, protocol.json, objectives.json)."""

import json
import os

import generalise as g


def pct(x):
    return f"{100 * x:.1f} %"


def ci_pct(ci):
    return f"[{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]"


def ci(c, digits=3):
    return f"[{c[0]:.{digits}f}, {c[1]:.{digits}f}]"


def yes(flag):
    return "**met**" if flag else "**missed**"


def target_lines(c_test, c_all, c_unseen):
    """The issue's three targets, met or missed, on each part of the test set."""
    lines = []
    for label, c in (("training families", c_test), ("all 500", c_all), ("unseen family (pillars)", c_unseen)):
        t = c["targets"]
        lines.append(f"- {label}: reach ≥ SFCR + 5 pp {yes(t['reach_plus_5pp'])} "
                     f"({pct(c['ffcr']['reach_rate'])} against {pct(c['sfcr']['reach_rate'])}); mean fitness ≤ 0.85 × SFCR "
                     f"{yes(t['fitness_at_most_0.85'])} ({c['fitness_ratio']:.3f}); paired difference CI below 0 "
                     f"{yes(t['difference_ci_below_0'])} ({ci(c['mean_difference_ci'])}).")
    return lines


def table_rows(rows, a_label="FFCR", b_label="SFCR"):
    """Paired comparison rows (label, g.compare(a, b)) as a Markdown table."""
    lines = [f"| set | fields | reach {a_label} | reach {b_label} | mean fitness {a_label} | mean fitness {b_label} | "
             f"{a_label} / {b_label} | paired difference, 95 % CI | wins / ties / losses |",
             "|---|---:|---|---|---|---|---:|---|---|"]
    for label, c in rows:
        lines.append(
            f"| {label} | {c['fields']} | {pct(c['ffcr']['reach_rate'])} {ci_pct(c['ffcr']['reach_ci'])} | "
            f"{pct(c['sfcr']['reach_rate'])} {ci_pct(c['sfcr']['reach_ci'])} | "
            f"{c['ffcr']['mean_fitness']:.3f} {ci(c['ffcr']['mean_fitness_ci'])} | "
            f"{c['sfcr']['mean_fitness']:.3f} {ci(c['sfcr']['mean_fitness_ci'])} | {c['fitness_ratio']:.3f} | "
            f"{c['mean_difference']:+.3f} {ci(c['mean_difference_ci'])} | {c['wins']} / {c['ties']} / {c['losses']} |")
    return lines


def terms_rows(rows):
    lines = ["| set | table | time | way | coll | wall |", "|---|---|---:|---:|---:|---:|"]
    for label, c in rows:
        for who in ("ffcr", "sfcr"):
            t = c[who]["terms"]
            lines.append(f"| {label} | {who.upper()} | {t['time']:.3f} | {t['way']:.3f} | {t['coll']:.3f} | {t['wall']:.3f} |")
    return lines


def pictures(out_dir, test, unseen, families, protocol):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"office": "#1f77b4", "corridor": "#ff7f0e", "rooms": "#2ca02c", "u_trap": "#d62728",
               "tour": "#9467bd", "pillars": "#8c564b", "hand": "#7f7f7f"}
    # 1. FFCR against SFCR per test field.
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    for result, marker in ((test, "o"), (unseen, "^")):
        for f_new, f_old in zip(result[0]["fields"], result[1]["fields"]):
            fam = g.family_of(f_new)
            ax.scatter(f_old["fitness"], f_new["fitness"], s=12, marker=marker, color=colours.get(fam, "black"),
                       alpha=0.6, linewidths=0)
    top = max(max(f["fitness"] for f in r["fields"]) for pair in (test, unseen) for r in pair)
    ax.plot([0.1, top], [0.1, top], color="black", linewidth=0.8, label="FFCR = SFCR")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("SFCR fitness (eq. 5, c = 1, 1, 1, 1)")
    ax.set_ylabel("FFCR fitness (results/general.json)")
    ax.set_title("Test fields: below the line, FFCR is better")
    for fam in ("office", "corridor", "rooms", "u_trap", "tour", "pillars"):
        ax.scatter([], [], color=colours[fam], marker="^" if fam == "pillars" else "o", label=fam + (" (unseen)" if fam == "pillars" else ""))
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "test-fitness.png"), dpi=110)
    plt.close(fig)

    # 2. Reach rate per family, with Wilson intervals.
    fig, ax = plt.subplots(figsize=(7.2, 4.0))
    names = list(families)
    for k, who in enumerate(("sfcr", "ffcr")):
        xs = [i + (k - 0.5) * 0.36 for i in range(len(names))]
        rates = [families[n][who]["reach_rate"] for n in names]
        low = [r - families[n][who]["reach_ci"][0] for r, n in zip(rates, names)]
        high = [families[n][who]["reach_ci"][1] - r for r, n in zip(rates, names)]
        ax.bar(xs, rates, width=0.34, yerr=[low, high], capsize=3, label=who.upper(),
               color="#bbbbbb" if who == "sfcr" else "#1f77b4")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels([n + ("\n(unseen)" if n == "pillars" else "") for n in names])
    ax.set_ylabel("fields with every target reached")
    ax.set_ylim(0, 1)
    ax.set_title("Reach rate per family on the test fields (95 % Wilson intervals)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "reach-by-family.png"), dpi=110)
    plt.close(fig)

    # 3. The learning curve.
    curve = protocol["curve"]
    sizes = [c["generated_fields"] for c in curve]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.8))
    a1.plot(sizes, [c["train_mean_fitness"] for c in curve], "o-", label="training fields")
    a1.plot(sizes, [c["test_mean_fitness"] for c in curve], "s-", label="test fields")
    a1.axhline(test[1]["total"] / len(test[1]["fields"]), color="#888888", linestyle="--", label="SFCR on test")
    a1.set_xscale("log")
    a1.set_xlabel("generated training fields (+ the 15 hand fields)")
    a1.set_ylabel("mean fitness (eq. 5)")
    a1.legend(fontsize=8)
    a2.plot(sizes, [c["train_reach_rate"] for c in curve], "o-", label="training fields")
    a2.plot(sizes, [c["test_reach_rate"] for c in curve], "s-", label="test fields")
    a2.axhline(g.reach_rate(test[1]["fields"]), color="#888888", linestyle="--", label="SFCR on test")
    a2.set_xscale("log")
    a2.set_xlabel("generated training fields (+ the 15 hand fields)")
    a2.set_ylabel("reach rate")
    a2.legend(fontsize=8)
    fig.suptitle(f"Learning curve at {g.CURVE_BUDGET} distinct evaluations per run")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "learning-curve.png"), dpi=110)
    plt.close(fig)


def table2_section(out, ev, sfcr_hand, sfcr_test, sfcr_unseen, sfcr_noise, sfcr_noise_unseen, sfcr_train):
    """The fine-tuned table (scripts/generalise table2) on the hand fields and, again, on the test sets."""
    tuned = {s: ev("general-table2-" + s) for s in ("hand", "test", "test_unseen", "train", "test-noise", "test_unseen-noise")}
    c_hand = g.compare(tuned["hand"], sfcr_hand)
    c_test = g.compare(tuned["test"], sfcr_test)
    c_unseen = g.compare(tuned["test_unseen"], sfcr_unseen)
    c_all = g.compare({"fields": tuned["test"]["fields"] + tuned["test_unseen"]["fields"]},
                      {"fields": sfcr_test["fields"] + sfcr_unseen["fields"]})
    seconds = g.load(os.path.join(out, "table2.json"))["seconds"]
    stage = g.load(os.path.join(g.ROOT, "experiments", "general-table2.json"))
    penalty, swarm = stage["protect"]["penalty"], stage["swarm"]
    lines = ["", "## Table II's fine-tuning stage (`results/general-table2.json`)", "",
             "`experiments/general-table2.json` continues `results/general.json` (its codes are particle 0) on the",
             f"same training fields and objective for {swarm['max_iterations']} iterations (a one-code local search once the",
             f"best has not improved for {swarm['local_search_stall']} iteration(s)), with the 15 hand fields protected against SFCR",
             f"(`\"protect\": {{\"penalty\": {penalty}, \"fields\": [hand], \"against\": \"sfcr\"}}`: {penalty} per unit of",
             "fitness lost to SFCR on any of them, a hard constraint in effect). The settings were chosen on the hand",
             "fields themselves (penalty 100 and 1,000 left 8 and 5 fields worse), never on a test set.",
             f"It took {seconds:.0f} s. On the hand fields it is better than SFCR on",
             f"{c_hand['wins']}, equal on {c_hand['ties']}, worse on {c_hand['losses']}.", "",
             "| field | fine-tuned | SFCR | fine-tuned reaches | SFCR reaches |", "|---|---:|---:|---|---|"]
    for a, b in zip(tuned["hand"]["fields"], sfcr_hand["fields"]):
        lines.append(f"| {a['field']} | {a['fitness']:.4f} | {b['fitness']:.4f} | {'yes' if a['reached'] else 'no'} | {'yes' if b['reached'] else 'no'} |")
    lines += ["", "The fine-tuned table on the test sets (judged once, as the chosen table was):", ""]
    lines += table_rows([("test, training families", c_test), ("test, unseen family (pillars)", c_unseen), ("test, all 500", c_all),
                         ("test with noise, training families", g.compare(tuned["test-noise"], sfcr_noise)),
                         ("test with noise, unseen family", g.compare(tuned["test_unseen-noise"], sfcr_noise_unseen)),
                         ("training (215)", g.compare(tuned["train"], sfcr_train))])
    lines += [""]
    lines += target_lines(c_test, c_all, c_unseen)
    return lines


def write(out, root):
    ev = lambda name: g.load(os.path.join(out, "evals", name + ".json"))
    protocol = g.load(os.path.join(out, "protocol.json"))
    test = (ev("general-test"), ev("sfcr-test"))
    unseen = (ev("general-test_unseen"), ev("sfcr-test_unseen"))
    test_all = ({"fields": test[0]["fields"] + unseen[0]["fields"]}, {"fields": test[1]["fields"] + unseen[1]["fields"]})
    noise = (ev("general-test-noise"), ev("sfcr-test-noise"))
    noise_unseen = (ev("general-test_unseen-noise"), ev("sfcr-test_unseen-noise"))
    train = (ev("general-train"), ev("sfcr-train"))
    hand = (ev("general-hand"), ev("sfcr-hand"))

    c_test = g.compare(*test)
    c_unseen = g.compare(*unseen)
    c_all = g.compare(*test_all)
    c_noise = g.compare(*noise)
    c_noise_unseen = g.compare(*noise_unseen)
    c_train = g.compare(*train)
    c_hand = g.compare(*hand)
    families = g.by_family(*test_all)
    pictures(os.path.join(root, "results"), test, unseen, families, protocol)

    general = g.load(os.path.join(root, "results", "general.json"))
    prov = general["provenance"]
    objectives_path = os.path.join(out, "objectives.json")
    objectives = g.load(objectives_path) if os.path.exists(objectives_path) else None

    lines = ["# Rules that transfer: train / validation / test", ""]
    lines += [
        "Produced by `scripts/generalise` (`scripts/generalise.py`, `scripts/generalise_report.py`) from",
        "`experiments/general.json`. The rule table is `results/general.json`: psfc-eval and the",
        "controller load it like any other table. FFCR below means that table, SFCR the single fixed",
        "rules (SPEC §4.5). Fitness is eq. 5 with c = 1, 1, 1, 1; reach rate is the share of fields",
        "on which every target is reached. Intervals are 95 %: Wilson for rates, a percentile",
        "bootstrap (10,000 resamples, fixed seed) for means and for the mean paired difference.",
        "",
        "## The protocol",
        "",
        "- **Training** (what the swarm sees): 200 generated fields, 40 each of office, corridor, rooms,",
        "  u_trap and tour, half of them sparse (density 0.3, seed 1) and half cluttered (0.7, seed 11),",
        "  and the 15 hand fields. All eight bbcs' 100 codes are searched at once (`\"bbcs\": \"all\"`),",
        "  SFCR's codes as one particle, against the whole table's objective.",
        "- **Validation**: 100 more (10 + 10 per training family, seeds 2 and 12). Choices are made here only.",
        "- **Test**: 400 more of the training families (40 + 40 each, seeds 3 and 13) and 100 of a family",
        "  that training never used, **pillars** (50 + 50, seeds 3 and 13), reported on its own. Judged",
        "  once, at the end. Every field is drawn by `eval::generate_field` (generator version 1) and",
        "  solvable by the planner; its time limit follows the planned path (`planner.hpp`).",
        "- **Choice rule**, fixed before any run: among the candidates whose validation reach rate is",
        "  at least SFCR's, the lowest mean validation fitness.",
        "",
    ]
    if objectives:
        lines += ["## The objective, chosen on validation (`scripts/generalise objectives`)", "",
                  f"SFCR on validation: reach {pct(objectives['sfcr']['reach_rate'])}, mean fitness "
                  f"{objectives['sfcr']['mean_fitness']:.3f}. Each objective trained once (seed 1, the same budget):", "",
                  "| objective | reach (validation) | mean fitness (validation) | hand fields better / worse than SFCR | time |",
                  "|---|---:|---:|---|---:|"]
        for name, v in objectives["variants"].items():
            lines.append(f"| `{name}`: `{json.dumps(v['objective'])}`{' + protect the hand fields' if v['protect_hand'] else ''} | "
                         f"{pct(v['reach_rate'])} | {v['mean_fitness']:.3f} | {v['hand_wins']} / {v['hand_losses']} | {v['seconds']:.0f} s |")
        lines += ["", f"Chosen by the rule: **{objectives['chosen']}**, which is what `experiments/general.json` uses.", ""]

    lines += ["## Selection among swarm seeds (validation)", "",
              "| candidate | reach | mean fitness |", "|---|---:|---:|",
              f"| SFCR | {pct(protocol['sfcr_validation']['reach_rate'])} | {protocol['sfcr_validation']['mean_fitness']:.3f} |"]
    for name, v in protocol["validation"].items():
        lines.append(f"| {name}{' (chosen)' if name == protocol['chosen'] else ''} | {pct(v['reach_rate'])} | {v['mean_fitness']:.3f} |")
    lines += ["", f"`results/general.json` is the {protocol['chosen']} run (experiment hash `{prov['experiment_hash'][:23]}…`, "
              f"{prov['evaluations']} distinct evaluations).", ""]

    lines += ["## Test", ""] + table_rows([("test, training families", c_test), ("test, unseen family (pillars)", c_unseen),
                                           ("test, all 500", c_all)])
    lines += ["", "Targets (the issue's), on the 400 test fields of the training families and on all 500:", ""]
    lines += target_lines(c_test, c_all, c_unseen)
    lines += ["", "How the paired differences are spread (FFCR − SFCR per field, test, all 500):", ""]
    diffs = sorted(((a["fitness"] - b["fitness"], a["field"]) for a, b in zip(*[t["fields"] for t in test_all])), reverse=True)
    values = [d for d, _ in diffs]
    import statistics
    lines += [f"- median {statistics.median(values):+.3f}; quartiles {values[3 * len(values) // 4]:+.3f} and {values[len(values) // 4]:+.3f};",
              f"- the five largest losses: " + ", ".join(f"{n} {d:+.2f}" for d, n in diffs[:5]) + ";",
              f"- the mean without the two largest losses: {statistics.fmean(values[2:]):+.3f}.",
              "", "So the mean is carried by a few fields where the optimised robot collides again and again (the coll",
              "term counts collision episodes), while the median field is about even: the optimised table wins more",
              "fields than it loses, by little.", ""]
    lines += ["", "Per family (test fields; pillars unseen):", ""] + table_rows(list(families.items()))
    lines += ["", "The four terms, mean per field:", ""] + terms_rows([("test, training families", c_test), ("unseen (pillars)", c_unseen)])
    lines += ["", "![FFCR against SFCR per test field](test-fitness.png)", "",
              "![Reach rate per family](reach-by-family.png)", ""]

    lines += [f"## With sonar noise ({g.NOISE_STD_M} m per echo)", "",
              "The same test fields with every echo disturbed (`psfc-eval --noise 0.05 --noise-seed 1`):", ""]
    lines += table_rows([("test, training families", c_noise), ("test, unseen family", c_noise_unseen)])
    lines += [""]

    lines += ["## Training fields and the hand fields (Table II)", ""] + table_rows([("training (215)", c_train), ("hand fields", c_hand)])
    lines += ["", f"On the 15 hand fields FFCR is better on {c_hand['wins']}, equal on {c_hand['ties']}, worse on {c_hand['losses']} "
              "(Table II's target: better on at least 12, worse on none).", "",
              "| field | FFCR | SFCR | FFCR reaches | SFCR reaches |", "|---|---:|---:|---|---|"]
    for a, b in zip(*[h["fields"] for h in hand]):
        lines.append(f"| {a['field']} | {a['fitness']:.4f} | {b['fitness']:.4f} | {'yes' if a['reached'] else 'no'} | {'yes' if b['reached'] else 'no'} |")

    if os.path.exists(os.path.join(out, "evals", "general-table2-hand.json")):
        lines += table2_section(out, ev, hand[1], test[1], unseen[1], noise[1], noise_unseen[1], train[1])

    lines += ["", "## Learning curve", "",
              f"Training on more generated fields (an equal share of each training family, with the 15 hand fields), each "
              f"run at {g.CURVE_BUDGET} distinct evaluations, judged on its own training fields and on the 400 test fields:", "",
              "| generated fields | training fields | reach (training) | mean fitness (training) | reach (test) | mean fitness (test) | time |",
              "|---:|---:|---:|---:|---:|---:|---:|"]
    for c in protocol["curve"]:
        lines.append(f"| {c['generated_fields']} | {c['training_fields']} | {pct(c['train_reach_rate'])} | {c['train_mean_fitness']:.3f} | "
                     f"{pct(c['test_reach_rate'])} | {c['test_mean_fitness']:.3f} | {c['seconds']:.0f} s |")
    lines += ["", "![Learning curve](learning-curve.png)", ""]

    timing = protocol["timing_s"]
    lines += ["## Time", "",
              f"`scripts/generalise` (protocol and report) took {timing['total'] / 60:.1f} minutes here (2 cores): "
              + ", ".join(f"{k} {v:.0f} s" for k, v in timing.items() if k != "total") + "."]
    table2_path = os.path.join(out, "table2.json")
    if os.path.exists(table2_path):
        t2 = g.load(table2_path)["seconds"]
        lines += [f"The table2 step took {t2:.0f} s more: {(timing['total'] + t2) / 60:.1f} minutes for the default steps."]
    lines += [""]
    with open(os.path.join(root, "results", "generalisation.md"), "w") as f:
        f.write("\n".join(lines))
