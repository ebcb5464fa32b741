#!/usr/bin/python3
"""scripts/benchmark_md.py on synthetic folders whose effects are known by construction: the
conclusions' signs (a report comparison b - a is swapped back to a - b), the verdicts, the survival
counts of the sensitivity section, the trial-budget table, the four headline metrics against sIT&E
with their Holm p, and the list of intervals that the Holm correction does not confirm.

Usage: test_benchmark_md.py SCRIPTS_DIR"""
import copy
import csv
import json
import os
import sys
import tempfile
import types

sys.path.insert(0, os.path.abspath(sys.argv[1]))
import benchmark_md  # noqa: E402

failures = []
ALGOS = ["ite", "moite", "site", "site-budget", "site-stop-b", "random-mapsafe"]
DAMAGES = ["locked_shoulder", "locked_hip"]


def check(cond, msg):
    if not cond:
        failures.append(msg)


def write_folder(d, unsafe, speed):
    """4 maps x 3 replicates; unsafe[a] and speed[a] give every run of a (map k adds k / 100 to speed,
    and replicate r adds r / 1000, so that medians and pairs are not ties)."""
    os.makedirs(d)
    with open(os.path.join(d, "experiment.yaml"), "w") as f:
        f.write("# Resolved by safe-ite experiment from /x/experiments/synthetic.yaml\n")
        f.write("damages: [%s]\nalgorithms: [%s]\n" % (", ".join(DAMAGES), ", ".join(ALGOS)))
    with open(os.path.join(d, "algorithms.json"), "w") as f:
        json.dump({"algorithms": [{"name": a, "title": a.upper()} for a in ALGOS],
                   "defaults_fingerprint": "00ff00ff00ff00ff", "settings": []}, f)
    with open(os.path.join(d, "timing.json"), "w") as f:
        json.dump({"machine": {"uname": "test", "nproc": 2}, "threads": 2,
                   "software": {"version": "0", "git_commit": "abc", "defaults_fingerprint": "00ff00ff00ff00ff"}}, f)
    cols = ["damage", "algorithm", "map", "replicate", "seed", "best_safe_speed", "unsafe_trials", "trials",
            "wall_time_s", "reval_speed", "recovered"]
    curves = [["damage", "algorithm", "map", "replicate", "trial", "best_safe_speed"]]
    with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for dmg in DAMAGES:
            for a in ALGOS:
                for k in range(1, 5):
                    for r in range(1, 4):
                        s = speed[a] + k / 100 + r / 1000
                        w.writerow([dmg, a, k, r, r, s, unsafe[a], 30, 1.0, s, 1 if unsafe[a] < 10 else 0])
                        for t in range(1, 31):
                            curves.append([dmg, a, k, r, t, s * t / 30])
    with open(os.path.join(d, "curves.csv"), "w", newline="") as f:
        csv.writer(f).writerows(curves)


def main():
    tmp = tempfile.mkdtemp()
    base_unsafe = {"ite": 20, "moite": 8, "site": 5, "site-budget": 2, "site-stop-b": 2, "random-mapsafe": 5}
    base_speed = {"ite": 0.10, "moite": 0.22, "site": 0.20, "site-budget": 0.19, "site-stop-b": 0.19,
                  "random-mapsafe": 0.15}
    write_folder(os.path.join(tmp, "benchmark-dev"), base_unsafe, base_speed)
    # the changed choice flips C1 (sIT&E now more unsafe than IT&E) and leaves the speeds
    flipped = dict(base_unsafe, site=25)
    write_folder(os.path.join(tmp, "sensitivity-threshold-p30"), flipped, base_speed)
    dev = benchmark_md.Folder(os.path.join(tmp, "benchmark-dev"))
    sens = benchmark_md.Folder(os.path.join(tmp, "sensitivity-threshold-p30"))

    e = dev.effect("locked_hip", "site", "ite", benchmark_md.UNSAFE)  # the report compares ite - site
    check(e is not None and abs(e[0] - (-15.0)) < 1e-9, f"C1 effect: {e}")
    check(e is not None and e[1] <= e[0] <= e[2], f"C1 interval: {e}")
    check(benchmark_md.verdict(e) == "lower", f"C1 verdict: {benchmark_md.verdict(e)}")
    e = dev.effect("locked_hip", "site-budget", "site-stop-b", benchmark_md.UNSAFE)
    check(benchmark_md.verdict(e) == "no clear difference", f"C8 verdict: {e}")
    e = dev.effect("locked_hip", "site", "ite", benchmark_md.SPEED)
    check(e is not None and abs(e[0] - 0.10) < 1e-9 and benchmark_md.verdict(e) == "higher", f"C2: {e}")
    check(benchmark_md.verdict(None) == "n/a", "no effect: n/a")

    text = "\n".join(benchmark_md.sensitivity_section(dev, [sens], "##"))
    check("- C1 (unsafe trials, sIT&E minus IT&E): 0 of 2" in text, "C1 must survive 0 of 2 changes:\n" + text)
    check("- C2 (best safe speed (measured), sIT&E minus IT&E): 2 of 2" in text, "C2 survives both:\n" + text)
    # sIT&E at 25 unsafe trials also loses its recovered runs (C3) and its lead on random-mapsafe (C5)
    check("- C5 (unsafe trials, sIT&E minus random-mapsafe): 0 of 2" in text, "C5 flips too:\n" + text)
    check("- C4 (best safe speed (measured), sIT&E minus random-mapsafe): 2 of 2" in text, "C4 stays:\n" + text)
    check(text.count("(changed)") == 6, f"C1, C3 and C5 change on both damages: {text.count('(changed)')}")

    budget = "\n".join(benchmark_md.budget_table(dev, "##"))
    # site's runs: speed 0.2 + k/100 + r/1000; after 15 trials half of it. After 30: median 0.227 (k 2-3, r 2)
    check("| locked_shoulder | SITE | " in budget and "0.227" in budget.split("| locked_shoulder | SITE | ")[1]
          .split("\n")[0], "budget table: sIT&E's median after 30 trials:\n" + budget)

    # decision 2: equal unsafe trials and a speed 0.19 against 0.19: no win, no loss
    check(benchmark_md.stop_b_decision(dev) == (False, [], []), f"decision 2: {benchmark_md.stop_b_decision(dev)}")
    beats_dir = os.path.join(tmp, "budget-beats")
    write_folder(beats_dir, dict(base_unsafe, **{"site-stop-b": 4}), base_speed)
    beats, wins, losses = benchmark_md.stop_b_decision(benchmark_md.Folder(beats_dir))
    check(beats and len(wins) == 2 and not losses, f"decision 2, fewer unsafe trials on both damages: {wins} {losses}")
    mixed_dir = os.path.join(tmp, "budget-mixed")
    write_folder(mixed_dir, dict(base_unsafe, **{"site-stop-b": 4}), dict(base_speed, **{"site-stop-b": 0.25}))
    beats, wins, losses = benchmark_md.stop_b_decision(benchmark_md.Folder(mixed_dir))
    check(not beats and len(wins) == 2 and len(losses) == 2, f"decision 2, safer but slower: {wins} {losses}")

    # the curves grow as t / 30: sIT&E minus IT&E is 0.1 after 30 trials and 0.1 / 3 after 10
    lines = benchmark_md.budget_conclusions(dev, "##")
    c2 = [x for x in lines if x.startswith("| C2: ") and "| locked_hip |" in x]
    check(len(c2) == 1 and "+0.033 [+0.033, +0.033] **higher**" in c2[0] and "+0.100 [+0.100, +0.100]" in c2[0],
          f"C2 after 10 and 30 trials: {c2}")
    # 4 maps of one sign: sign-flip p 2 / 2^4, doubled by Holm over the 2 damages
    check(len(c2) == 1 and c2[0].count("**higher** (0.250)") == 3, f"C2's Holm p at each budget: {c2}")
    check("- C2: the 30-trial verdict already holds in 4 of 4 (budget, damage) pairs" in lines, "\n".join(lines))

    args = types.SimpleNamespace(dev=os.path.join(tmp, "benchmark-dev"),
                                 sensitivity=[os.path.join(tmp, "sensitivity-threshold-p30")], heldout="",
                                 out=os.path.join(tmp, "page.md"), discussion="", root=tmp, figures=True)
    page = benchmark_md.page(args)
    check(page.startswith("# Development results"), "the development page's title")
    check("**These are development results.**" in page, "the development label")
    check("`benchmark-dev`" in page, "provenance names the folder relative to the root")
    check(os.path.exists(os.path.join(tmp, "page_fig_budget.png")), "the budget figure is drawn")
    check(benchmark_md.page(args) == page, "the page is deterministic")
    # per-map medians (one line per map in the figure) and the secondary pairwise tests, folded
    check("## Per-map medians" in page and "![page_fig_maps.png](page_fig_maps.png)" in page
          and os.path.exists(os.path.join(tmp, "page_fig_maps.png")), "the per-map section and its figure")
    check("## Secondary: pairwise tests on pairs of (map, replicate)" in page
          and page.count("<details>") == 2 and page.count("</details>") == 2, "the folded tables")
    args.heldout, args.sensitivity = args.dev, []
    held = benchmark_md.page(args)
    check(held.startswith("# Benchmark: held-out maps") and "development results" not in held, "held-out page")
    check("The same verdict on 16 of 16 (conclusion, damage) pairs." in held, "replication: a folder against itself")
    args.heldout = os.path.join(tmp, "sensitivity-threshold-p30")
    held = benchmark_md.page(args)
    check("The same verdict on 10 of 16 (conclusion, damage) pairs." in held, "replication: C1, C3, C5 differ")
    # MO-IT&E at the paper's reference: its own folder's medians beside the main run's
    write_folder(os.path.join(tmp, "moite-20bw"), dict(base_unsafe, moite=21), base_speed)
    args.heldout, args.moite_20bw = args.dev, os.path.join(tmp, "moite-20bw")
    held = benchmark_md.page(args)
    check("| locked_hip | map_max (main run) | 8.0 | " in held, "MO-IT&E at map_max:\n" + held)
    check("| locked_hip | 20 BW (the paper's) | 21.0 | " in held and "| +16.0 [+16.0, +16.0] (0.250) |" in held,
          "MO-IT&E at 20 BW and its unsafe trials against sIT&E, with the Holm p")
    # docs/benchmark.md's decision 1: all four metrics against sIT&E, each with its interval and Holm p
    # (2 damages x 4 maps: every sign-flip p is at least 2 / 2^4, Holm over 2 damages doubles it)
    for metric in ("unsafe trials", "speed (measured)", "speed (re-validated)", "recovered"):
        check(f"| {metric} vs sIT&E [95% CI] (Holm p) |" in held, f"headline column for {metric}")
    ite_row = [x for x in held.split("**2: locked_hip**")[1].split("\n")
               if x.startswith("| the paper's comparison | ITE |")]
    check(len(ite_row) == 1 and "| +15.0 [+15.0, +15.0] (0.250) |" in ite_row[0]
          and "| -100 pp [-100 pp, -100 pp] (0.250) |" in ite_row[0] and ite_row[0].count("(0.250)") == 4,
          f"IT&E against sIT&E on the four metrics: {ite_row}")
    check("With 4 maps no Holm p over the damages can go below 0.250: no per-damage difference here survives"
          in held, "4 maps: no difference survives Holm")
    check("**This check covers speed only** (C2, C4, C7)" in held and "(C1, C3, C5, C6, C8) are judged after 30 "
          "trials only" in held, "the trial-budget check says it covers speed only")
    # a speed ratio swapped: sIT&E over IT&E is the inverse of IT&E over sIT&E
    r = dev.ratio("locked_hip", "ite", "site", benchmark_md.SPEED)
    rs = dev.ratio("locked_hip", "site", "ite", benchmark_md.SPEED)
    check(r and rs and abs(r[0] * rs[0] - 1) < 1e-9 and abs(r[1] * rs[2] - 1) < 1e-9, f"swapped ratio: {r} {rs}")
    # with more maps: a clear interval whose Holm p is 0.05 or more is listed as not claimed, and the reverse
    many = copy.copy(dev)
    many.effects = copy.deepcopy(dev.effects)
    for e in many.effects.values():
        e["p_holm_smallest"] = 0.001
        e["p_holm_over_damages"] = 0.001 if benchmark_md.verdict((e["effect"], e["ci_low"], e["ci_high"])) != \
            "no clear difference" else 0.5
    many.effects[("locked_hip", "ite", "site", benchmark_md.UNSAFE)]["p_holm_over_damages"] = 0.2
    many.effects[("locked_hip", "random-mapsafe", "site", benchmark_md.UNSAFE)]["p_holm_over_damages"] = 0.01
    lines = benchmark_md.holm_disagreements(many, "site", benchmark_md.CURVE_ALGORITHMS,
                                            [benchmark_md.UNSAFE, benchmark_md.SPEED])
    check("- interval away from 0 but Holm p of 0.05 or more, so not claimed as a clear difference: ITE, unsafe "
          "trials, damage 2 (0.200)" in lines and "- Holm p below 0.05 but the interval holds 0: RANDOM-MAPSAFE, "
          "unsafe trials, damage 2 (0.010)" in lines, "Holm disagreements:\n" + "\n".join(lines))

    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("test_benchmark_md: all checks passed")


if __name__ == "__main__":
    main()
