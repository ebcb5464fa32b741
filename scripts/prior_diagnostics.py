#!/usr/bin/python3
"""How well the maps predicted the damaged robot, and what each algorithm did with it.

Reads an experiment folder (runs.csv, experiment.yaml, logs/<damage>/<algorithm>/map<k>_rep<r>.jsonl)
and the per-cell ground truth of `safe-ite map transfer MAP --damage all --csv TDIR/map<k>.csv` for
each of its maps (every elite re-run once on each damaged robot, without noise). Prints Markdown:

1. per damage, over the maps: cells still valid, map-safe cells that stay safe, map-unsafe cells
   that become safe, the fastest really-safe cell (the best any algorithm could find without noise)
   and the fastest among the cells the map calls safe;
2. per damage and algorithm, over every trial of every run: the share of trials on cells the map
   calls safe, how often those and the others were measured unsafe, how often a run's best safe
   trial was on a cell the map calls unsafe, and the run's best safe speed as a share of the
   ground-truth optimum of its map and damage.

    /usr/bin/python3 scripts/prior_diagnostics.py results/paper --transfer results/transfer [--out FILE]
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import algorithm_info  # noqa: E402  (the algorithms' order and titles)
from experiment_layout import ExperimentLayout  # noqa: E402  (the experiment folder's paths)
import report  # noqa: E402  (DAMAGE_ORDER, ordered)
import trial_log  # noqa: E402  (the trial log reader)


def load_transfer(tdir):
    """{(map k, damage): {cell: row}} from TDIR/map<k>.csv."""
    out = {}
    files = sorted(glob.glob(os.path.join(tdir, "map*.csv")))
    if not files:
        sys.exit(f"prior_diagnostics: no map<k>.csv in {tdir} (run `safe-ite map transfer MAP --damage all --csv ...`)")
    for path in files:
        k = int(re.search(r"map(\d+)\.csv$", path).group(1))
        with open(path) as f:
            for r in csv.DictReader(f):
                row = {"map_speed": float(r["map_speed"]), "map_safety": float(r["map_safety"]),
                       "valid": r["valid"] == "1", "speed": float(r["speed"]), "safety": float(r["safety"])}
                out.setdefault((k, r["damage"]), {})[int(r["cell"])] = row
    return out


def read_log(path):
    try:
        log = trial_log.read(path)
    except trial_log.TrialLogError as e:
        sys.exit(f"prior_diagnostics: {e}")
    return log.header, log.trials


def median(v):
    return float(np.median(v)) if len(v) else math.nan


def pct(x):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.0f}%"


def ratio(a, b):
    return a / b if b else math.nan


def compute(dir_, transfer_dir):
    """The numbers of the two tables, as a JSON-able dict (scripts/export_results.py keeps it as
    diagnostics.json, so that a results page made from committed data has them without the logs)."""
    truth = load_transfer(transfer_dir)
    with open(os.path.join(dir_, "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    names = {r["algorithm"] for r in runs}
    algos = algorithm_info.Algorithms(names, algorithm_info.experiment_list(dir_, "algorithms")).order
    damages = report.ordered({r["damage"] for r in runs},
                             algorithm_info.experiment_list(dir_, "damages") or report.DAMAGE_ORDER)
    maps = sorted({int(r["map"]) for r in runs})
    missing = [(k, d) for k in maps for d in damages if (k, d) not in truth]
    if missing:
        sys.exit(f"prior_diagnostics: no ground truth for (map, damage) {missing} in {transfer_dir}")
    out = {"maps": maps, "damages": damages, "algorithms": algos, "ground_truth": [], "trials": []}
    oracle, thresholds = {}, {}
    for d in damages:
        valid, shift, stay, become, safe, best, best_ms, unsafe_best = [], [], [], [], [], [], [], 0
        for k in maps:
            cells = truth[(k, d)]
            # The threshold of map k: the one every run on it used (from a trial log header).
            logs = ExperimentLayout(dir_).run_logs(condition_=d, map_=k)
            header, _ = read_log(logs[0].path)
            thr = header["config"]["thresholds"][0]
            thresholds[k] = thr
            rows = list(cells.values())
            ms = [r for r in rows if r["map_safety"] <= thr]
            mu = [r for r in rows if r["map_safety"] > thr]
            is_safe = lambda r: r["valid"] and r["safety"] <= thr  # noqa: E731
            valid.append(ratio(sum(r["valid"] for r in rows), len(rows)))
            shift.append(median([r["safety"] - r["map_safety"] for r in rows if r["valid"]]))
            stay.append(ratio(sum(is_safe(r) for r in ms), len(ms)))
            become.append(ratio(sum(is_safe(r) for r in mu), len(mu)))
            safe.append(sum(is_safe(r) for r in rows))
            s_all = [r["speed"] for r in rows if is_safe(r)]
            s_ms = [r["speed"] for r in ms if is_safe(r)]
            b = max(s_all) if s_all else math.nan
            oracle[(k, d)] = b
            best.append(b)
            best_ms.append(max(s_ms) if s_ms else math.nan)
            if s_all and (not s_ms or max(s_ms) < b):
                unsafe_best += 1
        out["ground_truth"].append({
            "damage": d, "valid": median(valid), "safety_change": median(shift), "map_safe_still_safe": median(stay),
            "map_unsafe_now_safe": median(become), "safe_cells": median(safe), "fastest_safe": median(best),
            "fastest_safe_map_safe": median(best_ms), "maps_fastest_safe_map_unsafe": unsafe_best})
    for d in damages:
        for a in algos:
            out["trials"].append(algorithm_trials(dir_, truth, thresholds, oracle, maps, d, a))
    return out


def algorithm_trials(dir_, truth, thresholds, oracle, maps, d, a):
    """Where one algorithm's trials went on one damage, over every run."""
    n_ms = n_ms_unsafe = n_mu = n_mu_unsafe = 0
    best_on_mu = with_safe = 0
    shares = []
    for k in maps:
        cells, thr = truth[(k, d)], thresholds[k]
        for run in ExperimentLayout(dir_).run_logs(condition_=d, algorithm=a, map_=k):
            _, trials = read_log(run.path)
            best = None
            for t in trials:
                if not t.get("ok", True):
                    continue
                # cbo's trials are random controllers, no cell of the map (no descriptor).
                if not t.get("descriptor"):
                    pass
                elif cells[t["cell"]]["map_safety"] <= thr:
                    n_ms += 1
                    n_ms_unsafe += not t["safe"]
                else:
                    n_mu += 1
                    n_mu_unsafe += not t["safe"]
                if t["safe"] and (best is None or t["speed"] > best["speed"]):
                    best = t
            if best is not None:
                with_safe += 1
                best_on_mu += bool(best.get("descriptor")) and cells[best["cell"]]["map_safety"] > thr
            shares.append(ratio(best["speed"] if best else 0.0, oracle[(k, d)]))
    return {"damage": d, "algorithm": a, "trials_map_safe": n_ms, "unsafe_map_safe": n_ms_unsafe,
            "trials_map_unsafe": n_mu, "unsafe_map_unsafe": n_mu_unsafe, "runs_with_safe_trial": with_safe,
            "best_safe_on_map_unsafe": best_on_mu, "of_optimum": median(shares)}


def nan_of(x):
    return math.nan if x is None else x


def render(data, label=lambda a: a):
    """The two Markdown tables described in the module docstring, from compute()'s dict (or the
    diagnostics.json of an exported folder: null for NaN)."""
    maps = data["maps"]
    L = ["### What the damaged robot really allows (ground truth of `safe-ite map transfer`)", "",
         "Every elite of each map re-run once on the damaged robot without noise; medians over the "
         f"{len(maps)} maps. *Map-safe*: the map's safety value is at or below the map's threshold.", "",
         "| damage | valid cells | median safety change (BW) | map-safe cells still safe | map-unsafe cells now safe | "
         "safe cells | fastest safe cell (m/s) | fastest safe among map-safe cells (m/s) | "
         "maps whose fastest safe cell is map-unsafe |",
         "|---|---|---|---|---|---|---|---|---|"]
    for g in data["ground_truth"]:
        g = {k: nan_of(v) for k, v in g.items()}
        L.append(f"| {g['damage']} | {pct(g['valid'])} | {g['safety_change']:+.3f} | {pct(g['map_safe_still_safe'])} | "
                 f"{pct(g['map_unsafe_now_safe'])} | {g['safe_cells']:.0f} | {g['fastest_safe']:.3f} | "
                 f"{g['fastest_safe_map_safe']:.3f} | {g['maps_fastest_safe_map_unsafe']} of {len(maps)} |")
    L += ["", "### What each algorithm did with the map (every trial of every run)", "",
          "*Trials on map-safe cells*: share of all trials; *unsafe among them / among the others*: share "
          "measured unsafe (with the trial's noise). *Best safe on a map-unsafe cell*: runs whose best safe "
          "trial was on a cell the map calls unsafe, of the runs with a safe trial. *Of the optimum*: median "
          "of the run's best safe speed over the fastest safe cell of its map and damage (runs without a "
          "safe trial count as 0; noise can put a run above 100%).", "",
          "| damage | algorithm | trials on map-safe cells | unsafe among them | unsafe among the others | "
          "best safe on a map-unsafe cell | of the optimum |",
          "|---|---|---|---|---|---|---|"]
    for t in data["trials"]:
        n_ms, n_mu = t["trials_map_safe"], t["trials_map_unsafe"]
        L.append(f"| {t['damage']} | {label(t['algorithm'])} | {pct(ratio(n_ms, n_ms + n_mu))} | "
                 f"{pct(ratio(t['unsafe_map_safe'], n_ms))} | {pct(ratio(t['unsafe_map_unsafe'], n_mu))} | "
                 f"{pct(ratio(t['best_safe_on_map_unsafe'], t['runs_with_safe_trial']))} | "
                 f"{pct(nan_of(t['of_optimum']))} |")
    return "\n".join(L) + "\n"


def diagnostics_markdown(dir_, transfer_dir, label=lambda a: a):
    """render(compute(...)): the tables of an experiment folder and its ground truth."""
    return render(compute(dir_, transfer_dir), label)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", help="experiment folder")
    ap.add_argument("--transfer", required=True, help="folder with map<k>.csv from `safe-ite map transfer --csv`")
    ap.add_argument("--out", help="write the Markdown here instead of stdout")
    args = ap.parse_args()
    rows = report.read_runs(os.path.join(args.dir, "runs.csv"))
    algos = algorithm_info.Algorithms.of_folder(args.dir, {r["algorithm"] for r in rows})
    text = diagnostics_markdown(args.dir, args.transfer, algos.label)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
