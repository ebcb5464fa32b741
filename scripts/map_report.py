#!/usr/bin/python3
"""Markdown report of a crawler map for docs/maps.md: what `safe-ite map show --json` says, the best
safe and unsafe elites, the best and median speed per safety bin and the coverage over evaluations.

The summary (evaluations, filled cells, best speed, the safety quartiles, the threshold and the
share of the fastest 10% of elites that are unsafe) is `safe-ite map show --json`'s, never
recomputed here; the tables come from the map (scripts/map_file.py) and MAP.stats.jsonl. A CVT map
(no bins) is tabulated over 12 equal safety intervals of its elites' descriptors.

Usage: map_report.py MAP.h5 [--stats MAP.stats.jsonl] [--safe-ite PATH]
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import algorithm_info  # noqa: E402  (same folder: finds the safe-ite binary)
import map_file  # noqa: E402  (same folder: the map reader)

CVT_INTERVALS = 12
MARKS = [1000, 2000, 5000, 10000, 20000, 30000, 50000, 75000, 100000, 150000, 200000]


def fail(msg):
    sys.exit(f"map_report: error: {msg}")


def find_safe_ite(given):
    """--safe-ite, else safe-ite on PATH, else the build tree's or the install prefix's binary."""
    found = algorithm_info.find_safe_ite(given)
    if not found:
        fail("cannot find safe-ite (put it on PATH or give --safe-ite PATH)")
    return found


def map_show(safe_ite, path):
    r = subprocess.run([safe_ite, "map", "show", path, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"safe-ite map show {path} --json failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def summary_lines(show, speed, safety):
    """The bullets: map show's numbers, then the best safe and unsafe elites under its threshold."""
    n, cells = show["filled_cells"], show["cells"]
    best = show.get("best_speed", show["best_objective"])
    q = show["safety_distribution"]
    out = [f"- map: `{show['map']}`, {show['evaluations']} evaluations ({show['invalid_evaluations']} invalid), "
           f"seed {show['seed']}",
           f"- filled cells: {n} of {cells} ({100.0 * show['coverage']:.1f}%); best speed {best:.3f} m/s; "
           f"median elite speed {np.median(speed):.3f} m/s",
           f"- safety over elites (BW): min {q['min']:.3f}, q1 {q['q1']:.3f}, median {q['median']:.3f}, "
           f"q3 {q['q3']:.3f}, max {q['max']:.3f}"]
    if "safety_threshold" not in show:
        return out + ["- no safety threshold in the map"]
    thr = show["safety_threshold"]
    out.append(f"- safety threshold: {thr:.3f} BW; fastest 10% of elites: "
               f"{100.0 * show['fastest_10pct_unsafe_share']:.1f}% unsafe")
    safe, unsafe = speed[safety <= thr], speed[safety > thr]
    out.append("- best safe elite: {:.3f} m/s; best unsafe elite: {:.3f} m/s".format(
        safe.max() if safe.size else float("nan"), unsafe.max() if unsafe.size else float("nan")))
    return out


def safety_bins(m, k):
    """Each elite's bin along dimension k, and the number of bins (a CVT map: equal intervals)."""
    if not m.is_cvt:
        return m.coords[:, k], int(m.bins[k])
    unit = (m.descriptors[:, k] - m.lower[k]) / (m.upper[k] - m.lower[k])
    return np.clip((unit * CVT_INTERVALS).astype(int), 0, CVT_INTERVALS - 1), CVT_INTERVALS


def bin_table(m, speed):
    if "safety" not in m.names:
        return ["(no safety dimension: no table per safety bin)"]
    k = m.names.index("safety")
    coords, bins = safety_bins(m, k)
    w = (m.upper[k] - m.lower[k]) / bins
    out = ["| safety bin (BW) | elites | best speed (m/s) | median speed (m/s) |", "|---|---|---|---|"]
    for b in range(bins):
        sel = coords == b
        lo, hi = m.lower[k] + b * w, m.lower[k] + (b + 1) * w
        if sel.any():
            out.append(f"| {lo:.1f}-{hi:.1f} | {sel.sum()} | {speed[sel].max():.3f} | {np.median(speed[sel]):.3f} |")
        else:
            out.append(f"| {lo:.1f}-{hi:.1f} | 0 | - | - |")
    return out


def coverage_table(stats):
    """The first stats line at or past each mark of MARKS, and the last line."""
    with open(stats) as f:
        rows = [json.loads(line) for line in f if line.strip()]
    picked, shown = [], set()
    for r in rows:
        marks = {m for m in MARKS if r["evaluations"] >= m} - shown
        if marks:
            shown |= marks
            picked.append(r)
    if rows and (not picked or picked[-1] is not rows[-1]):
        picked.append(rows[-1])
    return ["| evaluations | filled cells | QD-score | best speed (m/s) |", "|---|---|---|---|"] + [
        f"| {r['evaluations']} | {r['filled_cells']} | {r['qd_score']:.1f} | {r['best_objective']:.3f} |"
        for r in picked] if picked else []


def report(path, stats, safe_ite):
    show = map_show(safe_ite, path)
    try:
        with map_file.open_map(path) as m:
            speed = m.measure("speed") if m.has_measure("speed") else m.objectives
            safety = m.measure("safety")
            lines = summary_lines(show, speed, safety) + [""] + bin_table(m, speed)
    except map_file.MapError as e:
        fail(str(e))
    if os.path.exists(stats):
        table = coverage_table(stats)
        if table:
            lines += [""] + table
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("map")
    ap.add_argument("--stats", default=None, help="default: the map's <stem>.stats.jsonl")
    ap.add_argument("--safe-ite", default=None, help="the safe-ite binary (default: on PATH, or the build tree's)")
    a = ap.parse_args()
    if not os.path.exists(a.map):
        fail(f"{a.map}: no such file")
    stats = a.stats or (a.map[:-3] if a.map.endswith(".h5") else a.map) + ".stats.jsonl"
    sys.stdout.write(report(a.map, stats, find_safe_ite(a.safe_ite)))


if __name__ == "__main__":
    main()
