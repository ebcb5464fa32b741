#!/usr/bin/python3
"""Exports the small tables of a `safe-ite experiment` folder into results/<preset>/ (committed data).

The results pages (docs/results*.md) are made from what this writes, and nothing else, so that
anyone can regenerate and audit them from the repository (scripts/results_pages.py). The trial logs
and the maps stay out (large); what the pages read of them is kept as small summaries:

  runs.csv                 copied
  curves.csv.gz            curves.csv, compressed (byte-reproducible: no name, no time stamp), if the
                           result is at most --max-curves-mb; without it no curve figure
  experiment.yaml          the resolved config that produced the runs
  timing.json              machine, wall times, software (version, git commit, defaults_fingerprint)
  algorithms.json          `safe-ite algorithms --json` at export: the titles and the defaults'
                           fingerprint, so that a page does not depend on the binary at hand
  maps/map<k>.json         `safe-ite map show --json` of each map ("map": its file name only)
  maps/map<k>.build.json   the map build's last stats line (map<k>.stats.jsonl), if it has one
  log_summary.csv          per run, the best speed of any successful trial (the logs' only number the
                           hexapod page needs beside runs.csv)
  diagnostics.json         with --transfer: scripts/prior_diagnostics.py's numbers (the "Why" section)
  videos/index.json        the clip index of `safe-ite videos DIR`, if it was run (the clips are
                           the ones already beside the page)
  summary.json, summary.md report.py's statistics, recomputed from the exported files
  export.json              what was exported (format version, file list)

Usage: export_results.py DIR [--out results/<preset>] [--transfer TDIR] [--safe-ite PATH]
                             [--max-curves-mb N] [--maps-from EXPORTED] [--without-logs]
Without --out the files are added to DIR itself (an experiment run with --out results/<preset>).

--maps-from takes the map summaries from another exported folder that ran on the same map files (the
same maps.paths and maps.seeds in both experiment.yaml: checked), for a run whose maps are no longer on
the machine. --without-logs leaves log_summary.csv out when DIR has no logs/ folder (only the hexapod
page reads it); without it a missing log is an error.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import algorithm_info  # noqa: E402  (same folder)
import experiment_layout  # noqa: E402  (same folder: the experiment folder's paths)
from experiment_layout import ExperimentLayout  # noqa: E402

FORMAT = "safe-ite-results"
VERSION = 1
# The files a committed results folder may hold (.gitignore lets exactly these through).
TOP_FILES = ["runs.csv", "curves.csv.gz", "experiment.yaml", "timing.json", "algorithms.json", "log_summary.csv",
             "diagnostics.json", "summary.json", "summary.md", "export.json"]
COPIED = ["runs.csv", "experiment.yaml", "timing.json"]


def fail(msg):
    print(f"export_results: error: {msg}", file=sys.stderr)
    sys.exit(1)


def exported_files(dir_):
    """The relative paths of the export files present in dir_ (TOP_FILES, maps/*.json,
    videos/index.json), sorted."""
    out = [f for f in TOP_FILES if os.path.isfile(os.path.join(dir_, f))]
    maps = os.path.join(dir_, "maps")
    if os.path.isdir(maps):
        out += [os.path.join("maps", f) for f in sorted(os.listdir(maps)) if f.endswith(".json")]
    if os.path.isfile(os.path.join(dir_, "videos", "index.json")):
        out.append(os.path.join("videos", "index.json"))
    return sorted(out)


def copy_export(src, dst):
    """Copies only the export files of src into dst (what a checkout of the repository holds)."""
    for f in exported_files(src):
        os.makedirs(os.path.dirname(os.path.join(dst, f)), exist_ok=True)
        shutil.copyfile(os.path.join(src, f), os.path.join(dst, f))


def map_summary(path, safe_ite):
    """`safe-ite map show --json` of one map, else (no binary) its best objective and filled cells
    from scripts/map_file.py."""
    if safe_ite:
        r = subprocess.run([safe_ite, "map", "show", path, "--json"], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"safe-ite map show {path}: {r.stderr.strip()}")
        show = json.loads(r.stdout)
    else:
        import map_file
        with map_file.open_map(path) as m:
            objective = m.objectives
        show = {"best_objective": float(objective.max()), "filled_cells": int(objective.size)}
    show["map"] = os.path.basename(path)
    return show


def export_maps(dir_, out, exp, safe_ite):
    for k, path in enumerate(ExperimentLayout(dir_).map_paths(exp), start=1):
        if not os.path.exists(path) and os.path.exists(os.path.join(out, "maps", f"map{k}.json")):
            continue  # an exported folder exported again: its map summaries stay
        if not os.path.exists(path):
            fail(f"map {k}: {path} not found (the map summaries are made from the maps)")
        os.makedirs(os.path.join(out, "maps"), exist_ok=True)
        write_json(os.path.join(out, "maps", f"map{k}.json"), map_summary(path, safe_ite))
        stats = os.path.splitext(path)[0] + ".stats.jsonl"
        if os.path.exists(stats):
            with open(stats) as f:
                lines = [json.loads(x) for x in f if x.strip()]
            if lines:
                write_json(os.path.join(out, "maps", f"map{k}.build.json"), lines[-1])


def copy_maps_from(src, out, exp):
    """The map summaries of exported folder src, which must have run on exp's very map files."""
    mine = exp.get("maps") or {}
    theirs = (read_experiment(src).get("maps") or {})
    for key in ("paths", "seeds", "config", "evaluations"):
        if mine.get(key) != theirs.get(key):
            fail(f"--maps-from {src}: its maps.{key} ({theirs.get(key)}) is not this run's ({mine.get(key)})")
    n = len(ExperimentLayout(src).map_paths({"maps": theirs}))
    for k in range(1, n + 1):
        for name in (f"map{k}.json", f"map{k}.build.json"):
            f = os.path.join(src, "maps", name)
            if name == f"map{k}.json" and not os.path.exists(f):
                fail(f"--maps-from {src}: {f} not found (is it an exported folder?)")
            if os.path.exists(f):
                os.makedirs(os.path.join(out, "maps"), exist_ok=True)
                shutil.copyfile(f, os.path.join(out, "maps", name))


def export_log_summary(dir_, out, without_logs=False):
    import hexapod_md  # read_log: the best speed of any successful trial, and of the safe ones
    layout = ExperimentLayout(dir_)
    if not os.path.isdir(layout.logs_dir()) and os.path.exists(os.path.join(out, "log_summary.csv")):
        return  # an exported folder exported again: its log summary stays
    if without_logs:
        if os.path.isdir(layout.logs_dir()):
            fail(f"--without-logs: {layout.logs_dir()} exists (export its log summary instead)")
        print("export_results: --without-logs: no log_summary.csv (the hexapod page needs it; the others do not)",
              file=sys.stderr)
        return
    with open(layout.runs_csv(), newline="") as f:
        runs = list(csv.DictReader(f))
    gaps = bool(runs) and "gap" in runs[0]  # an experiment with `gaps:`: logs in logs/<damage>+<gap>/
    lines = ["damage,algorithm,map,replicate,best_speed" + (",gap" if gaps else "")]
    for r in runs:
        log = layout.run_log(experiment_layout.condition(r["damage"], r["gap"] if gaps else ""), r["algorithm"],
                             r["map"], r["replicate"])
        if not os.path.exists(log):
            fail(f"{log} not found (runs.csv names it)")
        best, _ = hexapod_md.read_log(log)
        lines.append(f"{r['damage']},{r['algorithm']},{r['map']},{r['replicate']},"
                     + ("" if best != best else repr(float(best))) + ("," + r["gap"] if gaps else ""))
    with open(os.path.join(out, "log_summary.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")


def write_json(path, data):
    with open(path, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
        f.write("\n")


def read_experiment(dir_):
    import yaml
    path = os.path.join(dir_, "experiment.yaml")
    if not os.path.exists(path):
        fail(f"{path}: no such file (is this an experiment output folder?)")
    with open(path) as f:
        return yaml.safe_load(f) or {}


def gzip_bytes(data):
    """data gzip-compressed without a file name or time stamp, so that one table gives one file."""
    import gzip
    import io
    buf = io.BytesIO()
    with gzip.GzipFile(filename="", mode="wb", fileobj=buf, mtime=0, compresslevel=9) as g:
        g.write(data)
    return buf.getvalue()


def export_curves(dir_, out, max_curves_mb):
    """out/curves.csv.gz from dir_/curves.csv (or dir_'s own curves.csv.gz), left out above
    max_curves_mb; an older export's plain curves.csv in out is removed."""
    gz = os.path.join(out, "curves.csv.gz")
    src = os.path.join(dir_, "curves.csv")
    if os.path.exists(src):
        with open(src, "rb") as f:
            data = gzip_bytes(f.read())
    elif os.path.exists(os.path.join(dir_, "curves.csv.gz")):
        with open(os.path.join(dir_, "curves.csv.gz"), "rb") as f:
            data = f.read()
    else:
        data = None
    if os.path.abspath(dir_) != os.path.abspath(out) and os.path.exists(os.path.join(out, "curves.csv")):
        os.remove(os.path.join(out, "curves.csv"))  # an export of before curves.csv.gz
    if data is not None and len(data) > max_curves_mb * 2**20:
        print(f"export_results: curves.csv.gz would be {len(data) / 2**20:.2f} MiB, more than --max-curves-mb "
              f"{max_curves_mb:g}: left out (no curve figure)", file=sys.stderr)
        data = None
    if data is None:
        if os.path.exists(gz) and os.path.abspath(dir_) != os.path.abspath(out):
            os.remove(gz)  # an earlier export's
        return
    with open(gz, "wb") as f:
        f.write(data)


def export(dir_, out, transfer="", safe_ite=None, max_curves_mb=1.0, maps_from="", without_logs=False):
    """Writes the export of experiment folder dir_ into out (may be dir_ itself); returns its files."""
    for f in ("runs.csv", "experiment.yaml"):
        if not os.path.exists(os.path.join(dir_, f)):
            fail(f"{os.path.join(dir_, f)}: no such file (is this an experiment output folder?)")
    exp = read_experiment(dir_)
    binary = algorithm_info.find_safe_ite(safe_ite)
    os.makedirs(out, exist_ok=True)
    same = os.path.abspath(dir_) == os.path.abspath(out)
    for f in COPIED:
        if not same and os.path.exists(os.path.join(dir_, f)):
            shutil.copyfile(os.path.join(dir_, f), os.path.join(out, f))
    export_curves(dir_, out, max_curves_mb)
    registry = algorithm_info.registry_from_binary(binary, [str(a) for a in exp.get("algorithms") or []])
    if registry is None:
        fail("no safe-ite binary answered `algorithms --json` (give --safe-ite PATH): the titles and the "
             "defaults' fingerprint are part of the export")
    write_json(os.path.join(out, "algorithms.json"), registry)
    if maps_from:
        copy_maps_from(maps_from, out, exp)
    else:
        export_maps(dir_, out, exp, binary)
    export_log_summary(dir_, out, without_logs)
    if transfer:
        import prior_diagnostics
        import report
        write_json(os.path.join(out, "diagnostics.json"),
                   report.json_safe(prior_diagnostics.compute(dir_, transfer)))
    if os.path.exists(os.path.join(dir_, "videos", "index.json")) and not same:
        os.makedirs(os.path.join(out, "videos"), exist_ok=True)
        shutil.copyfile(os.path.join(dir_, "videos", "index.json"), os.path.join(out, "videos", "index.json"))
    write_json(os.path.join(out, "export.json"), {"format": FORMAT, "version": VERSION, "files": []})
    write_summary(out)
    files = exported_files(out)
    write_json(os.path.join(out, "export.json"), {"format": FORMAT, "version": VERSION, "files": files})
    return files


def write_summary(out):
    """summary.json and summary.md of the exported folder (report.py, no figures)."""
    import report
    _, summary, _ = report.summarize_folder(out)
    with open(os.path.join(out, "summary.json"), "w") as f:
        f.write(report.summary_json_text(summary))
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(report.markdown(summary))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", metavar="DIR", help="experiment output folder (runs.csv, experiment.yaml, logs, maps)")
    ap.add_argument("--out", default="", help="the export folder, e.g. results/paper (default: DIR itself)")
    ap.add_argument("--transfer", default="", help="folder of `safe-ite map transfer --csv` files map<k>.csv: "
                    "adds diagnostics.json (the results page's \"Why\" section)")
    ap.add_argument("--safe-ite", default=None, help="the safe-ite binary (default: PATH, then the build tree)")
    ap.add_argument("--max-curves-mb", type=float, default=1.0,
                    help="leave curves.csv.gz out above this size (default %(default)s MiB: git's "
                    "tracked files stay small)")
    ap.add_argument("--maps-from", default="", metavar="EXPORTED",
                    help="copy the map summaries from this exported folder (same maps.paths and seeds: checked), "
                    "for a run whose maps are gone")
    ap.add_argument("--without-logs", action="store_true",
                    help="DIR has no logs/: leave log_summary.csv out (only the hexapod page needs it)")
    args = ap.parse_args()
    files = export(args.dir, args.out or args.dir, args.transfer, args.safe_ite, args.max_curves_mb,
                   args.maps_from, args.without_logs)
    print(f"export_results: {len(files)} files in {args.out or args.dir}: {', '.join(files)}")


if __name__ == "__main__":
    main()
