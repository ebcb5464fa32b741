#!/usr/bin/python3
"""scripts/merge_runs.py on two tiny experiment folders: the algorithms are renamed A@LABEL, every
run is kept, titles and order are written, and folders that differ in more than their maps are
refused with the key that differs."""
import csv
import os
import subprocess
import sys
import tempfile

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def write_folder(d, evaluations, replicates=2, trials=30, algorithms=("ite", "site")):
    os.makedirs(d)
    with open(os.path.join(d, "experiment.yaml"), "w") as f:
        f.write(f"maps: {{config: /x/{evaluations}.yaml, seeds: [51, 52], evaluations: {evaluations}}}\n"
                f"damages: [locked_hip, combined]\nalgorithms: [{', '.join(algorithms)}]\n"
                f"replicates: {replicates}\ntrials: {trials}\n")
    with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["damage", "algorithm", "map", "replicate", "seed", "best_safe_speed", "unsafe_trials",
                    "trials"])
        for dmg in ("locked_hip", "combined"):
            for a in algorithms:
                for k in (1, 2):
                    for r in (1, 2):
                        w.writerow([dmg, a, k, r, r, 0.1 * k + evaluations / 1e6, 3 if a == "site" else 9, trials])


def run(scripts, *args):
    return subprocess.run([sys.executable, os.path.join(scripts, "merge_runs.py"), "--safe-ite", "none", *args],
                          capture_output=True, text=True)


def check_subset(scripts, t, a):
    """--algorithms merges a few algorithms of a larger experiment with a smaller one."""
    big = os.path.join(t, "big")
    write_folder(big, 30000, algorithms=("ite", "moite", "site"))
    r = run(scripts, "--out", os.path.join(t, "out4"), f"small={a}", f"big={big}")
    check(r.returncode != 0 and "differ in more than their maps: algorithms" in r.stderr, f"no subset: {r.stderr}")
    out = os.path.join(t, "out5")
    r = run(scripts, "--algorithms", "site,ite", "--out", out, f"small={a}", f"big={big}")
    check(r.returncode == 0, f"subset merge failed: {r.stderr}")
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        names = sorted({x["algorithm"] for x in csv.DictReader(f)})
    check(names == ["ite@big", "ite@small", "site@big", "site@small"], f"subset names: {names}")
    with open(os.path.join(out, "experiment.yaml")) as f:
        text = f.read()
    check("algorithms: [site@small, ite@small, site@big, ite@big]" in text, f"subset order: {text}")
    r = run(scripts, "--algorithms", "moite", "--out", os.path.join(t, "out6"), f"small={a}", f"big={big}")
    check(r.returncode != 0 and "did not run moite" in r.stderr, f"missing algorithm: {r.stderr}")


def main():
    scripts = os.path.abspath(sys.argv[1])
    with tempfile.TemporaryDirectory() as t:
        a, b, bad, out = (os.path.join(t, n) for n in ("a", "b", "bad", "out"))
        write_folder(a, 30000)
        write_folder(b, 15000)
        write_folder(bad, 15000, trials=20)
        r = run(scripts, "--out", out, "--title", "half=MAP-Elites 15k", f"full={a}", f"half={b}")
        check(r.returncode == 0, f"merge failed: {r.stderr}")
        with open(os.path.join(out, "runs.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        check(len(rows) == 32, f"{len(rows)} merged runs, expected 32")
        check({x["algorithm"] for x in rows} == {"ite@full", "site@full", "ite@half", "site@half"},
              f"names: {sorted({x['algorithm'] for x in rows})}")
        with open(os.path.join(out, "experiment.yaml")) as f:
            text = f.read()
        check("algorithms: [ite@full, site@full, ite@half, site@half]" in text, f"order: {text}")
        with open(os.path.join(out, "algorithms.json")) as f:
            check('"ite, MAP-Elites 15k maps"' in f.read(), "the --title is used")
        r = run(scripts, "--out", os.path.join(t, "out2"), f"full={a}", f"short={bad}")
        check(r.returncode != 0 and "differ in more than their maps: trials" in r.stderr, f"refusal: {r.stderr}")
        check(not os.path.exists(os.path.join(t, "out2")), "a refused merge writes nothing")
        r = run(scripts, "--out", os.path.join(t, "out3"), f"x={a}", f"x={b}")
        check(r.returncode != 0 and "its own label" in r.stderr, f"duplicate label: {r.stderr}")
        check_subset(scripts, t, a)
    for f in failures:
        print("FAIL:", f)
    print("test_merge_runs:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
