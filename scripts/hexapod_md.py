#!/usr/bin/python3
"""Writes docs/results-hexapod.md from a `safe-ite experiment` output folder of the hexapod preset.

Puts the measured figures beside those Cully et al. (Nature 2015) give for IT&E on their hexapod:
trials until the stop rule, the time a trial budget costs on the robot, the recovered speed as a
fraction of the intact robot's, and (beyond Cully et al., who had no safety criterion) unsafe trials.

Reads DIR/experiment.yaml, DIR/runs.csv, DIR/timing.json, every trial log DIR/logs/DAMAGE/ALGO/*.jsonl
(the best speed of any trial, which IT&E reports, besides the best safe one) and the maps (their best
elite's speed is the intact speed; MAP.stats.jsonl gives the build time). An exported folder
(results/<preset>/, scripts/export_results.py) has no logs and no maps: its log_summary.csv and
maps/map<k>.json (+ .build.json) hold what the page reads of them. The map-level statistics and
the pairs tests are report.py's (summarize_folder).

Usage: hexapod_md.py DIR [--out docs/results-hexapod.md] [--commit SHA]
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import map_file  # noqa: E402  (same folder: the map reader)
from experiment_layout import ExperimentLayout  # noqa: E402  (same folder: the experiment folder's paths)
import report  # noqa: E402  (same folder: the statistics, quartiles, fmt_q, fmt_p, fmt_a12)
import trial_log  # noqa: E402  (same folder: the trial log reader)

# What Cully et al. 2015 state (abstract and main text; ../shared/REFERENCE.md section 2). Their
# per-damage speeds are in their Fig. 3 and are not restated here: no copy of the paper is at hand.
CULLY = {"trials": "about 10 (at most 20)", "time": "under 2 minutes",
         "speed": "their Fig. 3 (not restated)", "unsafe": "not measured (no safety criterion)"}


def fail(msg):
    print(f"hexapod_md.py: error: {msg}", file=sys.stderr)
    sys.exit(1)


def fmt(x, digits):
    return "-" if x is None or math.isnan(x) else f"{x:.{digits}f}"


def fmt_q(xs, digits):
    """Median [quartiles] of a list (report.py's percentiles), "-" when empty."""
    q = report.quartiles(xs)
    return "-" if math.isnan(q[1]) else report.fmt_q(q, digits)


def read_experiment(d):
    path = os.path.join(d, "experiment.yaml")
    if not os.path.exists(path):
        fail(f"{d} has no experiment.yaml (not a safe-ite experiment folder)")
    with open(path) as f:
        first = f.readline()
        exp = yaml.safe_load(first + f.read())
    m = re.search(r"from (\S+)", first)
    exp["_preset"] = m.group(1) if m else path
    return exp


def read_map(path):
    """Intact speed (the best elite's), filled cells, and the build's last stats line."""
    if not os.path.exists(path):
        fail(f"map {path} not found (the intact speed is its best elite's)")
    try:
        with map_file.open_map(path) as m:
            objective = m.objectives
    except map_file.MapError as e:
        fail(str(e))
    info = {"path": path, "intact_speed": float(objective.max()), "cells": int(objective.size)}
    stats = os.path.splitext(path)[0] + ".stats.jsonl"
    if os.path.exists(stats):
        with open(stats) as f:
            lines = [json.loads(x) for x in f if x.strip()]
        if lines:
            info["stats"] = lines[-1]
    return info


def read_exported_map(d, k):
    """The same from an exported folder: maps/map<k>.json (`safe-ite map show --json`) and
    maps/map<k>.build.json (the build's last stats line)."""
    path = os.path.join(d, "maps", f"map{k}.json")
    if not os.path.exists(path):
        fail(f"{path} not found (the exported map summary: scripts/export_results.py)")
    with open(path) as f:
        show = json.load(f)
    info = {"path": path, "intact_speed": float(show["best_objective"]), "cells": int(show["filled_cells"])}
    build = os.path.join(d, "maps", f"map{k}.build.json")
    if os.path.exists(build):
        with open(build) as f:
            info["stats"] = json.load(f)
    return info


def exported(d):
    return os.path.exists(os.path.join(d, "export.json"))


def read_maps(d, exp):
    if exported(d):
        return [read_exported_map(d, k + 1) for k in range(len(ExperimentLayout(d).map_paths(exp)))]
    return [read_map(p) for p in ExperimentLayout(d).map_paths(exp)]


def read_log(path):
    """Best speed over every successful trial, and over the safe ones, from one trial log."""
    best, best_safe = math.nan, math.nan
    try:
        trials = trial_log.read(path).trials
    except trial_log.TrialLogError as e:
        fail(str(e))
    for t in trials:
        if not t.get("ok"):
            continue
        best = t["speed"] if math.isnan(best) else max(best, t["speed"])
        if t.get("safe"):
            best_safe = t["speed"] if math.isnan(best_safe) else max(best_safe, t["speed"])
    return best, best_safe


def read_log_summary(d):
    """{(damage, algorithm, map, replicate): best speed of any trial} of an exported folder."""
    path = os.path.join(d, "log_summary.csv")
    if not os.path.exists(path):
        fail(f"{path} not found (what the page reads of the trial logs: scripts/export_results.py)")
    with open(path) as f:
        return {(r["damage"], r["algorithm"], int(r["map"]), int(r["replicate"])):
                float(r["best_speed"]) if r["best_speed"] != "" else math.nan for r in csv.DictReader(f)}


def read_runs(d, maps):
    path = os.path.join(d, "runs.csv")
    if not os.path.exists(path):
        fail(f"{path} not found")
    summaries = read_log_summary(d) if exported(d) else None
    runs = []
    with open(path) as f:
        for r in csv.DictReader(f):
            m = int(r["map"])
            key = (r["damage"], r["algorithm"], m, int(r["replicate"]))
            if summaries is not None:
                if key not in summaries:
                    fail(f"{os.path.join(d, 'log_summary.csv')} has no row for run {key} (runs.csv names it)")
                best = summaries[key]
                best_safe = float(r["best_safe_speed"]) if r["best_safe_speed"] != "" else math.nan
            else:
                log = ExperimentLayout(d).run_log(r["damage"], r["algorithm"], m, r["replicate"])
                if not os.path.exists(log):
                    fail(f"{log} not found (runs.csv names it)")
                best, best_safe = read_log(log)
            intact = maps[m - 1]["intact_speed"]
            runs.append({"damage": r["damage"], "algorithm": r["algorithm"], "map": m,
                         "trials": int(r["trials"]), "unsafe": int(r["unsafe_trials"]),
                         "stopped_by_rule": r["stop_reason"].startswith("ratio"),
                         "wall_time_s": float(r["wall_time_s"] or "nan"),
                         "best_fraction": best / intact if intact > 0 else math.nan,
                         "safe_fraction": (0.0 if math.isnan(best_safe) else best_safe) / intact
                         if intact > 0 else math.nan,
                         "no_safe": math.isnan(best_safe)})
    if not runs:
        fail(f"{path} has no runs")
    return runs


def robot_minutes(run, episode):
    """Time on the robot: the trials' episodes plus the computation between them (the run's wall time)."""
    return (run["trials"] * episode + (0.0 if math.isnan(run["wall_time_s"]) else run["wall_time_s"])) / 60


def headline_table(runs, algorithms, episode, label):
    rows = ["| | Cully et al. 2015 (IT&E) | " + " | ".join(label(a) for a in algorithms) + " |",
            "|---|---|" + "---|" * len(algorithms)]

    def cells(fn, digits):
        return " | ".join(fmt_q([fn(r) for r in runs if r["algorithm"] == a], digits) for a in algorithms)

    rows.append(f"| trials until the stop rule | {CULLY['trials']} | " + cells(lambda r: r["trials"], 0) + " |")
    stopped = " | ".join(
        f"{sum(r['stopped_by_rule'] for r in runs if r['algorithm'] == a)} of "
        f"{sum(r['algorithm'] == a for r in runs)}" for a in algorithms)
    rows.append(f"| runs stopped by the 0.9 rule (not the trial budget) | most | {stopped} |")
    rows.append(f"| minutes on the robot ({episode:g} s episodes + computation) | {CULLY['time']} | "
                + cells(lambda r: robot_minutes(r, episode), 2) + " |")
    rows.append(f"| best speed / intact speed | {CULLY['speed']} | " + cells(lambda r: r["best_fraction"], 2) + " |")
    rows.append("| best *safe* speed / intact speed (no safe trial: 0) | - | "
                + cells(lambda r: r["safe_fraction"], 2) + " |")
    rows.append(f"| unsafe trials | {CULLY['unsafe']} | " + cells(lambda r: r["unsafe"], 0) + " |")
    return rows


def damage_table(runs, damages, algorithms, label):
    rows = ["| damage | algorithm | trials | stopped by the rule | best speed / intact | "
            "best safe speed / intact | unsafe trials | runs without a safe trial |",
            "|---|---|---|---|---|---|---|---|"]
    for d in damages:
        for a in algorithms:
            g = [r for r in runs if r["damage"] == d and r["algorithm"] == a]
            if not g:
                continue
            rows.append(f"| {d} | {label(a)} | {fmt_q([r['trials'] for r in g], 0)} | "
                        f"{sum(r['stopped_by_rule'] for r in g)} of {len(g)} | "
                        f"{fmt_q([r['best_fraction'] for r in g], 2)} | {fmt_q([r['safe_fraction'] for r in g], 2)} | "
                        f"{fmt_q([r['unsafe'] for r in g], 0)} | {sum(r['no_safe'] for r in g)} |")
    return rows


def tests_table(summary, damages, label):
    """sIT&E against IT&E, sIT&E-B and sIT&E-delta against sIT&E: report.py's pairs tests (secondary)."""
    rows = [f"These are {report.SECONDARY_LABEL}.", "",
            "| damage | pair | pairs | unsafe trials: Holm p | A12 | "
            "best safe speed (no safe trial: 0): Holm p | A12 |",
            "|---|---|---|---|---|---|---|"]
    for dmg in damages:
        for a, b in (("ite", "site"), ("site", "site-budget"), ("site", "site-delta")):
            t = next((t for t in summary["tests"] if t["damage"] == dmg and {t["a"], t["b"]} == {a, b}), None)
            if t is None:
                continue
            rows.append(f"| {dmg} | {label(t['a'])} vs {label(t['b'])} | {t['pairs']} | "
                        f"{report.fmt_p(t['p_holm_unsafe_trials'])} | {report.fmt_a12(t['a12_unsafe_trials'])} | "
                        f"{report.fmt_p(t['p_holm_best_safe_speed_no_safe_as_0'])} | "
                        f"{report.fmt_a12(t['a12_best_safe_speed_no_safe_as_0'])} |")
    return rows


def maps_table(maps):
    rows = ["| map | evaluations | filled cells | intact speed m/s (best elite) | build time | evaluations/s |",
            "|---|---|---|---|---|---|"]
    for i, m in enumerate(maps):
        s = m.get("stats", {})
        minutes = s.get("elapsed_s", math.nan) / 60
        rows.append(f"| {i + 1} | {s.get('evaluations', '-')} | {m['cells']} | {m['intact_speed']:.3f} | "
                    f"{fmt(minutes, 1)} min | {fmt(s.get('evals_per_s', math.nan), 1)} |")
    return rows


def provenance(d, exp, commit):
    timing = report.read_timing(d)
    machine = timing.get("machine", {})
    software = timing.get("software", {})
    commit = commit or software.get("git_commit", "unknown")
    fp = software.get("defaults_fingerprint")
    return [f"- Preset: `{os.path.basename(exp['_preset'])}` (resolved config: "
            f"`results/{os.path.basename(d)}/experiment.yaml`); command: `safe-ite experiment --config "
            "experiments/hexapod.yaml --out results/hexapod --threads 2`, then "
            "`scripts/export_results.py results/hexapod` and `scripts/results_pages.py`.",
            f"- Commit {commit[:12]}; algorithm defaults' fingerprint {fp or 'not recorded'}; "
            f"{machine.get('nproc', '?')} cores, {timing.get('threads', '?')} threads.",
            f"- {timing.get('runs', '?')} runs; "
            f"adaptation {fmt(timing.get('adaptation_time_s', math.nan) / 60, 1)} min wall, "
            f"{fmt(timing.get('adaptation_cpu_s', math.nan) / 60, 1)} CPU-min; map building "
            f"{fmt(timing.get('map_time_s', math.nan) / 60, 1)} min wall in this run."]


def page(d, commit, options=report.DEFAULT_OPTIONS, discussion=None):
    exp = read_experiment(d)
    maps = read_maps(d, exp)
    runs = read_runs(d, maps)
    _, summary, algos = report.summarize_folder(d, options)
    algorithms = [a for a in summary["algorithms"] if any(r["algorithm"] == a for r in runs)]
    damages = [x for x in exp["damages"] if any(r["damage"] == x for r in runs)]
    episode = float(exp["maps"].get("episode_duration") or 0) or 5.0
    out = ["# Results: the hexapod (generated by scripts/hexapod_md.py; do not edit by hand)", "",
           *provenance(d, exp, commit), "",
           "## Beside Cully et al. (Nature 2015)", "",
           "Medians [quartiles] over every damage, map and replicate. The intact speed is the map's best "
           "elite (the undamaged robot's fastest gait in simulation).", "",
           report.revalidation_note(summary), "",
           *headline_table(runs, algorithms, episode, algos.label), "",
           "## Per damage", "", *damage_table(runs, damages, algorithms, algos.label), "",
           *report.map_effects_markdown(summary), "",
           *report.per_map_markdown(summary), "",
           "## Secondary: pairwise tests on pairs of (map, replicate) (paired Wilcoxon signed-rank, Holm-corrected "
           "per damage; A12 > 0.5: the first is larger)", "", *tests_table(summary, damages, algos.label), "",
           "## The maps", "", *maps_table(maps), ""]
    notes = discussion if discussion is not None else os.path.join(SOURCE, "experiments", "hexapod-discussion.md")
    if os.path.exists(notes):
        with open(notes) as f:
            out += ["## Discussion", "", f.read().strip(), ""]
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", metavar="DIR", help="output folder of safe-ite experiment (hexapod preset), or its export")
    ap.add_argument("--out", default=os.path.join(SOURCE, "docs", "results-hexapod.md"))
    ap.add_argument("--commit", default="", help="commit to name (default: the one in DIR/timing.json)")
    report.add_options(ap)
    args = ap.parse_args()
    text = page(args.dir, args.commit, report.options_of(args))
    with open(args.out, "w") as f:
        f.write(text)
    print(f"hexapod_md.py: wrote {args.out}")


if __name__ == "__main__":
    main()
