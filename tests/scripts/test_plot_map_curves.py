#!/usr/bin/python3
"""scripts/plot_map_curves.py on two tiny experiment folders with known stats lines: the mean,
lowest and highest over maps at a count between lines (linear interpolation), a resumed map's
lines read as one curve, a count past the last line reported at that line, and a bad line refused
with its file and line number."""
import json
import os
import subprocess
import sys
import tempfile

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def write_map(path, lines):
    with open(path, "w") as f:
        for evaluations, qd in lines:
            f.write(json.dumps({"evaluations": evaluations, "qd_score": qd, "coverage": qd / 1000.0,
                                "best_objective": qd / 100.0}) + "\n")


def main():
    scripts = os.path.abspath(sys.argv[1])
    script = os.path.join(scripts, "plot_map_curves.py")
    with tempfile.TemporaryDirectory() as t:
        a = os.path.join(t, "a", "maps")
        os.makedirs(a)
        write_map(os.path.join(a, "map1.stats.jsonl"), [(1000, 10), (2000, 20), (3000, 30)])
        # Resumed: the second run's lines come after the first's count, its first line repeats it.
        write_map(os.path.join(a, "map2.stats.jsonl"), [(1000, 30), (2000, 40), (2000, 40), (4000, 60)])
        summary = os.path.join(t, "s.json")
        r = subprocess.run([sys.executable, script, f"A={os.path.dirname(a)}", "--out", os.path.join(t, "f.png"),
                            "--at", "1500,9000", "--summary", summary], capture_output=True, text=True)
        check(r.returncode == 0, f"plot failed: {r.stderr}")
        with open(summary) as f:
            s = json.load(f)["A"]
        p = s.get("1500", {})
        check(abs(p.get("qd_score_mean", 0) - 25.0) < 1e-9, f"mean at 1500: {p}")
        check(p.get("qd_score_min") == 15.0 and p.get("qd_score_max") == 35.0, f"band at 1500: {p}")
        check(abs(p.get("coverage_mean", 0) - 2.5) < 1e-9, f"coverage in percent: {p}")
        last = s.get("3000", {})
        check(last.get("evaluations") == 3000 and abs(last.get("qd_score_mean", 0) - 40.0) < 1e-9,
              f"a count past the shortest map's last line is reported at that line: {s}")
        with open(os.path.join(a, "map2.stats.jsonl"), "a") as f:
            f.write("{not json\n")
        r = subprocess.run([sys.executable, script, f"A={os.path.dirname(a)}", "--out", os.path.join(t, "g.png")],
                           capture_output=True, text=True)
        check(r.returncode != 0 and "map2.stats.jsonl:5" in r.stderr, f"bad line: {r.stderr}")
        r = subprocess.run([sys.executable, script, f"B={t}", "--out", os.path.join(t, "h.png")],
                           capture_output=True, text=True)
        check(r.returncode != 0 and "no maps/*.stats.jsonl" in r.stderr, f"empty folder: {r.stderr}")
    for f in failures:
        print("FAIL:", f)
    print("test_plot_map_curves:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
