#!/usr/bin/env python3
"""hexapod_md.py on a small experiment folder made here: 2 maps, 2 damages, 2 algorithms, 3 replicates.

Checks the figures of the page against direct computations: trials until the stop rule, the runs the
0.9 rule stopped, the best speed of any trial and of the safe ones over the map's best elite (a run
without a safe trial counts 0), unsafe trials, minutes on the robot, and the maps' build figures; and
that a folder without runs.csv or with a missing log fails with a message naming it.

Usage: test_hexapod_md.py PATH/TO/hexapod_md.py   (exit 0 when every check passes)
"""
import json
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

INTACT = {1: 0.40, 2: 0.50}
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def trial(k, speed, safe):
    return {"type": "trial", "trial": k, "ok": True, "speed": speed, "safe": safe}


def write_folder(d):
    """Run (damage, algo, map, rep): the trials' (speed, safe), the stop reason, the run's wall time."""
    with open(os.path.join(d, "experiment.yaml"), "w") as f:
        f.write("# Resolved by safe-ite experiment from /x/experiments/hexapod.yaml\n"
                "maps: {config: /x/configs/map_hexapod.yaml, seeds: [1, 2], evaluations: 400, episode_duration: 5}\n"
                "damages: [removed_left_front, combined]\nalgorithms: [ite, site]\nreplicates: 3\n")
    os.makedirs(os.path.join(d, "maps"))
    for m, intact in INTACT.items():
        with h5py.File(os.path.join(d, "maps", f"map{m}.h5"), "w") as f:  # what hexapod_md.py reads of a map
            f.attrs["format"], f.attrs["format_version"] = np.bytes_(b"safe-ite-map"), np.int32(3)
            f.create_dataset("elites/objective", data=np.array([0.1, intact, 0.2]))
        with open(os.path.join(d, "maps", f"map{m}.stats.jsonl"), "w") as f:
            f.write(json.dumps({"evaluations": 200, "elapsed_s": 30.0}) + "\n")
            f.write(json.dumps({"evaluations": 400, "elapsed_s": 60.0 * m, "evals_per_s": 400 / (60.0 * m)}) + "\n")
    rows, expected = [], []
    for dmg in ("removed_left_front", "combined"):
        for algo in ("ite", "site"):
            for m in (1, 2):
                for rep in (1, 2, 3):
                    n = 2 + rep + (algo == "site")
                    speeds = [0.05 * (i + 1) * m for i in range(n)]
                    safe = [algo == "site" or i % 2 == 0 for i in range(n)]
                    if dmg == "combined" and algo == "ite" and rep == 3:
                        safe = [False] * n  # no safe trial: 0
                    ratio = rep != 2
                    reason = (f"ratio: best observation 1 >= 0.9 x max predicted 1 (after {n} trials)" if ratio
                              else f"budget: {n} of {n} trials done")
                    log = os.path.join(d, "logs", dmg, algo, f"map{m}_rep{rep}.jsonl")
                    os.makedirs(os.path.dirname(log), exist_ok=True)
                    with open(log, "w") as f:
                        f.write(json.dumps({"type": "header", "format": "safe-ite-trial-log", "version": 1}) + "\n")
                        for i in range(n):
                            f.write(json.dumps(trial(i + 1, speeds[i], safe[i])) + "\n")
                        f.write(json.dumps({"type": "summary"}) + "\n")
                    best_safe = max([s for s, ok in zip(speeds, safe) if ok], default=None)
                    unsafe = sum(not s for s in safe)
                    rows.append(f"{dmg},{algo},{m},{rep},{rep},{best_safe if best_safe is not None else ''},{unsafe},"
                                f"{n},0,,,{reason},{0.5 * rep}")
                    expected.append({"algo": algo, "dmg": dmg, "trials": n, "ratio": ratio, "unsafe": unsafe,
                                     "best": max(speeds) / INTACT[m],
                                     "safe": (best_safe or 0.0) / INTACT[m],
                                     "minutes": (n * 5 + 0.5 * rep) / 60})
    with open(os.path.join(d, "runs.csv"), "w") as f:
        f.write("damage,algorithm,map,replicate,seed,best_safe_speed,unsafe_trials,trials,failed_trials,"
                "first_safe_trial,best_cell,stop_reason,wall_time_s\n" + "\n".join(rows) + "\n")
    with open(os.path.join(d, "timing.json"), "w") as f:
        json.dump({"runs": len(rows), "adaptation_time_s": 120, "adaptation_cpu_s": 200, "map_time_s": 180,
                   "threads": 2, "machine": {"nproc": 2}, "software": {"git_commit": "abcdef1234567890"}}, f)
    return expected


def q(xs, digits):
    a = np.percentile(xs, [25, 50, 75])  # the inclusive quartiles of statistics.quantiles
    return f"{a[1]:.{digits}f} [{a[0]:.{digits}f}, {a[2]:.{digits}f}]"


def check_page(text, expected):
    for algo, name in (("ite", "IT&E"), ("site", "sIT&E")):
        e = [x for x in expected if x["algo"] == algo]
        for label, key, digits in (("trials until the stop rule", "trials", 0),
                                   ("best speed / intact speed", "best", 2),
                                   ("unsafe trials", "unsafe", 0), ("minutes on the robot", "minutes", 2)):
            line = next((row for row in text.splitlines() if row.startswith(f"| {label}")), "")
            column = 3 if algo == "ite" else 4
            cells = [c.strip() for c in line.split("|")]
            got = cells[column] if len(cells) > column else ""
            want = q([x[key] for x in e], digits)
            check(got == want, f"{name} {label}: {got!r} != {want!r}")
        stopped = sum(x["ratio"] for x in e)
        check(f"{stopped} of {len(e)}" in text, f"{name}: {stopped} of {len(e)} stopped by the rule missing")
    g = [x for x in expected if x["algo"] == "ite" and x["dmg"] == "combined"]
    row = f"| combined | IT&E | {q([x['trials'] for x in g], 0)} | {sum(x['ratio'] for x in g)} of 6 | " \
          f"{q([x['best'] for x in g], 2)} | {q([x['safe'] for x in g], 2)} | {q([x['unsafe'] for x in g], 0)} | 2 |"
    check(row in text, f"per-damage row missing: {row}")
    for needle in ("| 1 | 400 | 3 | 0.400 | 1.0 min | 6.7 |", "| 2 | 400 | 3 | 0.500 | 2.0 min | 3.3 |",
                   "Commit abcdef123456", "about 10 (at most 20)", "under 2 minutes",
                   "## Map-level effects", "## Secondary: pairwise tests"):
        check(needle in text, f"page lacks {needle!r}")


def main():
    script = sys.argv[1]
    with tempfile.TemporaryDirectory() as d:
        expected = write_folder(d)
        page = os.path.join(d, "page.md")
        subprocess.run([sys.executable, script, d, "--out", page], check=True, stdout=subprocess.DEVNULL)
        with open(page) as f:
            check_page(f.read(), expected)
        os.remove(os.path.join(d, "logs", "combined", "site", "map2_rep3.jsonl"))
        r = subprocess.run([sys.executable, script, d, "--out", page], capture_output=True, text=True)
        check(r.returncode != 0 and "map2_rep3.jsonl not found" in r.stderr, f"missing log: {r.stderr!r}")
        os.remove(os.path.join(d, "runs.csv"))
        r = subprocess.run([sys.executable, script, d, "--out", page], capture_output=True, text=True)
        check(r.returncode != 0 and "runs.csv not found" in r.stderr, f"missing runs.csv: {r.stderr!r}")
    for f in failures:
        print("FAIL:", f)
    print("test_hexapod_md:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
