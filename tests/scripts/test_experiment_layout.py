#!/usr/bin/env python3
"""scripts/experiment_layout.py, the scripts' experiment folder, against the C++ ExperimentLayout's
spelling (tests/core/test_experiment_layout.cpp: the same paths and the same names taken or refused),
map_paths on the forms of maps.paths/maps.seeds, and run_logs on a folder made here.

Usage: test_experiment_layout.py SCRIPTS_DIR   (exit 0 when every check passes)
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.abspath(sys.argv[1]))
import experiment_layout  # noqa: E402
from experiment_layout import ExperimentLayout, RunLogName, ShardRecordName  # noqa: E402

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


# Every path of the folder, as the C++ spells them (ExperimentLayout.EveryPathOfTheFolder).
out = ExperimentLayout("out")
for got, want in ((out.resolved_config(), "out/experiment.yaml"), (out.maps_dir(), "out/maps"),
                  (out.map(3), "out/maps/map3.h5"), (out.logs_dir(), "out/logs"),
                  (out.algorithm_logs("combined+gap-easy", "site"), "out/logs/combined+gap-easy/site"),
                  (out.run_log("combined", "site", 2, 5), "out/logs/combined/site/map2_rep5.jsonl"),
                  (out.run_log("combined", "site", "2", "5"), "out/logs/combined/site/map2_rep5.jsonl"),
                  (out.runs_csv(), "out/runs.csv"), (out.curves_csv(), "out/curves.csv"),
                  (out.timing_json(), "out/timing.json"), (out.summary_json(), "out/summary.json"),
                  (out.summary_md(), "out/summary.md"), (out.videos_dir(), "out/videos"),
                  (out.shards_dir(), "out/shards"), (out.shard_record(3, 8), "out/shards/shard-3-of-8.json"),
                  (ExperimentLayout("out/").map(1), "out/maps/map1.h5"),
                  (ExperimentLayout("/abs/x").run_log("d", "a", 1, 1), "/abs/x/logs/d/a/map1_rep1.jsonl")):
    check(got == want, f"{got!r} != {want!r}")
check(experiment_layout.condition("combined") == "combined", "a condition without a gap is the damage")
check(experiment_layout.condition("combined", "gap-easy") == "combined+gap-easy", "a condition with a gap")
check(experiment_layout.split_condition("combined+gap-easy") == ("combined", "gap-easy"), "split with a gap")
check(experiment_layout.split_condition("combined") == ("combined", ""), "split without a gap")

# Only the names it writes are runs' logs and shard records (the C++ test's cases).
for m, r in ((1, 1), (2, 20), (10, 1000), (123456789, 987654321)):
    name = experiment_layout.run_log_name(m, r)
    check(experiment_layout.parse_run_log_name(name) == RunLogName(m, r), f"{name} reads back")
check(experiment_layout.run_log_name(4, 7) == "map4_rep7.jsonl", "run_log_name")
for other in ("", "map1_rep1.json", "map1_rep1.jsonl.bak", "map01_rep1.jsonl", "map1_rep01.jsonl",
              "map0_rep1.jsonl", "map-1_rep1.jsonl", "map+1_rep1.jsonl", "map_rep1.jsonl", "map1_rep.jsonl",
              "map1rep1.jsonl", "Map1_rep1.jsonl", "map1_rep1jsonl", "map1234567890_rep1.jsonl", "notes.jsonl",
              "map1_rep1.jsonl/", " map1_rep1.jsonl", "map1_rep1.jsonl\n", "map١_rep1.jsonl"):
    check(experiment_layout.parse_run_log_name(other) is None, f"{other!r} is not a run's log")
for i, n in ((1, 1), (3, 8), (100000, 100000)):
    name = experiment_layout.shard_record_name(i, n)
    check(experiment_layout.parse_shard_record_name(name) == ShardRecordName(i, n), f"{name} reads back")
for other in ("", "shard-0-of-2.json", "shard-3-of-2.json", "shard-01-of-2.json", "shard-1-of-2.jsonl",
              "shard-1-of-2.json.tmp", "shard-1of-2.json", "shard--1-of-2.json", "shard-1-of-.json"):
    check(experiment_layout.parse_shard_record_name(other) is None, f"{other!r} is not a shard record")

# map_paths: maps.paths where it names one, else the default; as many as maps.seeds, else maps.paths.
for exp, want in (({"maps": {"seeds": [1, 2]}}, ["out/maps/map1.h5", "out/maps/map2.h5"]),
                  ({"maps": {"paths": ["/m/a.h5", "/m/b.h5"]}}, ["/m/a.h5", "/m/b.h5"]),
                  ({"maps": {"paths": ["/m/a.h5", ""], "seeds": [1, 2, 3]}},
                   ["/m/a.h5", "out/maps/map2.h5", "out/maps/map3.h5"]),
                  ({"maps": {"paths": None, "seeds": None}}, []), ({"maps": None}, []), ({}, [])):
    check(out.map_paths(exp) == want, f"map_paths({exp}): {out.map_paths(exp)} != {want}")

# run_logs: the runs' logs present, sorted by path, filtered; other files and folders are not runs.
with tempfile.TemporaryDirectory() as tmp:
    layout = ExperimentLayout(tmp)
    check(layout.run_logs() == [], "no logs/ folder: no runs")
    runs = [("combined", "site", 1, 2), ("combined", "site", 1, 10), ("combined", "ite", 2, 1),
            ("locked+gap-easy", "site", 1, 1)]
    for c, a, m, r in runs:
        os.makedirs(layout.algorithm_logs(c, a), exist_ok=True)
        open(layout.run_log(c, a, m, r), "w").close()
    for stray in ("combined/site/notes.jsonl", "combined/site/map1_rep2.jsonl.bak", "combined/site/map01_rep1.jsonl",
                  "combined/stray.jsonl", ".hidden/site/map1_rep1.jsonl"):
        os.makedirs(os.path.dirname(os.path.join(layout.logs_dir(), stray)), exist_ok=True)
        open(os.path.join(layout.logs_dir(), stray), "w").close()
    os.makedirs(os.path.join(layout.algorithm_logs("combined", "ite"), "map3_rep1.jsonl"))  # a folder
    found = layout.run_logs()
    check([(x.condition, x.algorithm, x.map, x.replicate) for x in found] ==
          [("combined", "ite", 2, 1), ("combined", "site", 1, 10), ("combined", "site", 1, 2),
           ("locked+gap-easy", "site", 1, 1)], f"run_logs: {found}")
    check(all(x.path == layout.run_log(x.condition, x.algorithm, x.map, x.replicate) for x in found),
          "each run's path is run_log's")
    check([(x.damage, x.gap) for x in found][-1] == ("locked", "gap-easy"), "a run's damage and gap")
    check([x.replicate for x in layout.run_logs(condition_="combined", algorithm="site", map_=1)] == [10, 2],
          "filtered by condition, algorithm and map")
    check([x.algorithm for x in layout.run_logs(map_="2")] == ["ite"], "a map given as text")
    check(layout.run_logs(condition_="locked") == [], "a damage is not its conditions with gaps")
    check(layout.run_logs(algorithm="cbo") == [], "an algorithm without logs")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("test_experiment_layout: ok")
