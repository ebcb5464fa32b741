#!/usr/bin/python3
"""scripts/gap_md.py on a synthetic gap experiment whose figures are known: 2 gaps x 2 maps x 2
replicates of site, site-multi and site-oracle, and a second folder whose site-multi runs join as
another label. Checks the table's cells, trials to 90% of the oracle, the paired comparisons and the
refusals; then scripts/map_weights.py on three small logs. Usage: test_gap_md.py SCRIPTS_DIR"""
import csv
import os
import subprocess
import sys
import tempfile

scripts = sys.argv[1]
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


RUN_COLS = ["damage", "algorithm", "map", "replicate", "seed", "best_safe_speed", "unsafe_trials", "trials",
            "failed_trials", "first_safe_trial", "best_cell", "stop_reason", "wall_time_s", "reval_speed",
            "reval_noise_free_speed", "reval_safe_share", "reval_noisy_reruns", "reval_noise_free_safe",
            "recovered", "gap"]


def write_folder(d, algos):
    """Each run's curve: best safe speed `top` x t / 5 at trial t (5 trials); unsafe trials `u`."""
    os.makedirs(d)
    runs, curves = [], []
    for gap in ("nominal", "gap-hard"):
        for m in (1, 2):
            for r in (1, 2):
                for a, (top, u) in algos.items():
                    top = top * (0.5 if gap == "gap-hard" else 1.0)
                    runs.append({"damage": "d", "algorithm": a, "map": m, "replicate": r, "seed": r,
                                 "best_safe_speed": top, "unsafe_trials": u, "trials": 5, "failed_trials": 0,
                                 "first_safe_trial": 1, "best_cell": 1, "stop_reason": "budget",
                                 "wall_time_s": 1, "reval_speed": top, "reval_noise_free_speed": top,
                                 "reval_safe_share": 1, "reval_noisy_reruns": 5, "reval_noise_free_safe": 1,
                                 "recovered": 1, "gap": gap})
                    for t in range(1, 6):
                        curves.append({"damage": "d", "algorithm": a, "map": m, "replicate": r, "trial": t,
                                       "best_safe_speed": top * t / 5, "gap": gap})
    with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, RUN_COLS)
        w.writeheader()
        w.writerows(runs)
    with open(os.path.join(d, "curves.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, ["damage", "algorithm", "map", "replicate", "trial", "best_safe_speed", "gap"])
        w.writeheader()
        w.writerows(curves)


def run(*args):
    return subprocess.run([sys.executable, os.path.join(scripts, "gap_md.py"), *args], capture_output=True,
                          text=True)


with tempfile.TemporaryDirectory() as tmp:
    main, other = os.path.join(tmp, "main"), os.path.join(tmp, "other")
    # site reaches 0.09 (= 90% of the oracle's 0.1 at trial 5), site-multi 0.1 (at trial 5 too: 0.1 x 4/5
    # < 0.09), the oracle 0.1; unsafe trials 2, 1, 0.
    write_folder(main, {"site": (0.09, 2), "site-multi": (0.1, 1), "site-oracle": (0.1, 0)})
    write_folder(other, {"site-multi": (0.05, 3)})
    r = run(main, "--also", other + ":site-multi=site-multi (ml)", "--draws", "200")
    check(r.returncode == 0, "gap_md runs: " + r.stderr)
    out = r.stdout
    rows = {tuple(c.strip() for c in line.strip("|").split("|"))[:2]: [c.strip() for c in line.strip("|").split("|")]
            for line in out.splitlines() if line.startswith("| nominal") or line.startswith("| gap-hard")}
    site = rows.get(("nominal", "site"))
    check(site is not None and site[2] == "4" and site[3] == "2 [2, 2]", f"site's unsafe trials: {site}")
    check(site is not None and site[5] == "0.090", f"site's best safe speed: {site}")
    check(site is not None and site[8] == "4 of 4" and site[9] == "5", f"site reaches 90% at trial 5: {site}")
    ml = rows.get(("nominal", "site-multi (ml)"))
    check(ml is not None and ml[8] == "0 of 4" and ml[9] == "-", f"the other folder's label, never at 90%: {ml}")
    hard = rows.get(("gap-hard", "site-multi"))
    check(hard is not None and hard[5] == "0.050", f"gap-hard halves the speeds: {hard}")
    check("| nominal | site-multi - site | 4 | -1.00 [-1.00, -1.00] | 4 / 0 | +0.0100 [+0.0100, +0.0100] | 4 / 0 |"
          in out, "the paired comparison site-multi - site:\n" + out)
    check("site-multi - site-oracle" in out, "site-multi is compared with the oracle by default")
    bad = run(main, "--compare", "site:cbo")
    check(bad.returncode != 0 and "no runs of cbo" in bad.stderr, "an unknown comparison is refused: " + bad.stderr)
    bad = run(main, "--also", other + ":site=x")
    check(bad.returncode != 0 and "no run of site" in bad.stderr, "--also of a missing algorithm: " + bad.stderr)
    bad = run(tmp)
    check(bad.returncode != 0 and "runs.csv" in bad.stderr, "a folder without runs.csv: " + bad.stderr)

# scripts/map_weights.py: two site-multi logs and one site log (no weights, left out).
with tempfile.TemporaryDirectory() as tmp:
    import json

    def log(path, weights_per_trial, maps_of_trials):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            extra = {"map": 1, "replicate": 2, "map_profiles": ["gap-easy"]}
            f.write(json.dumps({"type": "header", "format": "safe-ite-trial-log", "version": 1, "extra": extra}) + "\n")
            for t, (w, m) in enumerate(zip(weights_per_trial, maps_of_trials), 1):
                line = {"type": "trial", "trial": t, "extra": {"map": m}}
                if w is not None:
                    line["map_weights"] = w
                f.write(json.dumps(line) + "\n")
            f.write('{"type": "tri')  # a torn last line

    log(os.path.join(tmp, "logs", "d+gap-easy", "site-multi", "map1_rep2.jsonl"), [[0.5, 0.5], [0.2, 0.8]], [0, 1])
    log(os.path.join(tmp, "logs", "d+nominal", "site-multi", "map1_rep2.jsonl"), [[0.6, 0.4]], [1])
    log(os.path.join(tmp, "logs", "d+nominal", "site", "map1_rep2.jsonl"), [None], [0])
    r = subprocess.run([sys.executable, os.path.join(scripts, "map_weights.py"), tmp, "--summary"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "map_weights runs: " + r.stderr)
    with open(os.path.join(tmp, "map_weights.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 2, f"two site-multi runs: {rows}")
    easy = [x for x in rows if x["gap"] == "gap-easy"]
    check(easy and easy[0]["most_likely"] == "gap-easy" and easy[0]["weight_gap-easy"] == "0.8" and
          easy[0]["tried_from_nominal"] == "1" and easy[0]["trials"] == "2", f"the gap-easy run: {easy}")
    check("gap-easy: most likely at the end gap-easy 1 (of 1); own profile's map 1 of 1" in r.stdout, r.stdout)
    r = subprocess.run([sys.executable, os.path.join(scripts, "map_weights.py"), os.path.join(tmp, "logs")],
                       capture_output=True, text=True)
    check(r.returncode != 0 and "no logs/" in r.stderr, "a folder without logs/: " + r.stderr)
    # Files that are not runs' logs (by their names) are not read; a run's log with a bad line
    # before its last (not a cut last line) is an error naming the file and line, not skipped.
    with open(os.path.join(tmp, "logs", "d+nominal", "site-multi", "notes.jsonl"), "w") as f:
        f.write("not a log\n")
    r = subprocess.run([sys.executable, os.path.join(scripts, "map_weights.py"), tmp],
                       capture_output=True, text=True)
    check(r.returncode == 0, "a file not named as a run's log is left alone: " + r.stderr)
    bad = os.path.join(tmp, "logs", "d+nominal", "site-multi", "map2_rep1.jsonl")
    log(bad, [[0.6, 0.4], [0.5, 0.5]], [1, 0])
    with open(bad) as f:
        lines = f.read().split("\n")
    lines[1] = lines[1][:10]  # trial 1 torn in the middle of the log
    with open(bad, "w") as f:
        f.write("\n".join(lines))
    r = subprocess.run([sys.executable, os.path.join(scripts, "map_weights.py"), tmp],
                       capture_output=True, text=True)
    check(r.returncode != 0 and bad + ": line 2: not JSON" in r.stderr, "a corrupt line is an error: " + r.stderr)

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("test_gap_md: ok")
