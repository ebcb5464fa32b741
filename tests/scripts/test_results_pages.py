#!/usr/bin/env python3
"""scripts/export_results.py and scripts/results_pages.py on synthetic experiment folders made here.

Three small experiments (written by tests/apps/test_hexapod_md.py's write_folder: 2 maps, 2 damages,
2 algorithms, 3 replicates, with trial logs and maps), named as the paper, safe-ite and hexapod
presets, are exported into results/<preset>/ of a scratch source tree with a stand-in safe-ite
(`algorithms --json`, `map show --json`). Checks:
- the export holds the small tables only (no log, no map), and each page made from the export
  equals the page made from the experiment folder itself (logs and maps);
- results_pages.py writes the pages, --check then passes; it fails when a page was edited, when a
  committed runs.csv changed, when one of a page's folders is missing; files beside the export
  (logs) do not change the page; with no committed data it exits 77 (skipped).

Usage: test_results_pages.py SCRIPTS_DIR   (exit 0 when every check passes)
"""
import gzip
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import warnings

SCRIPTS = os.path.abspath(sys.argv[1])
sys.path.insert(0, SCRIPTS)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "apps"))
import export_results  # noqa: E402
import hexapod_md  # noqa: E402
import report  # noqa: E402
import results_md  # noqa: E402
import results_pages  # noqa: E402
import test_hexapod_md  # noqa: E402  (write_folder: a small experiment folder with logs and maps)

failures = []
REGISTRY = {"algorithms": [{"name": "ite", "title": "IT&E"}, {"name": "site", "title": "sIT&E"}],
            "defaults_fingerprint": "0123456789abcdef", "settings": []}
FAKE_SAFE_ITE = """#!%s
import json, sys
import h5py
if sys.argv[1:3] == ["algorithms", "--json"] and sys.argv[3:4] in ([], ["--fingerprint-of"]):
    print(json.dumps(%r))
elif sys.argv[1:3] == ["map", "show"]:
    with h5py.File(sys.argv[3]) as f:
        o = f["elites/objective"][:]
    print(json.dumps({"best_objective": float(o.max()), "filled_cells": int(o.size), "map": sys.argv[3]}))
else:
    sys.exit("fake safe-ite: unexpected " + " ".join(sys.argv[1:]))
"""


def check(cond, msg):
    if not cond:
        failures.append(msg)


def make_experiment(d, preset):
    os.makedirs(d)
    test_hexapod_md.write_folder(d)
    with open(os.path.join(d, "experiment.yaml")) as f:
        text = f.read().replace("/x/experiments/hexapod.yaml", f"/x/experiments/{preset}")
    with open(os.path.join(d, "experiment.yaml"), "w") as f:
        f.write(text)
    with open(os.path.join(d, "timing.json")) as f:
        timing = json.load(f)
    timing.update(runs_run=timing["runs"], runs_skipped=0, maps=[{"action": "built"}, {"action": "built"}])
    timing["software"]["defaults_fingerprint"] = REGISTRY["defaults_fingerprint"]
    with open(os.path.join(d, "timing.json"), "w") as f:
        json.dump(timing, f)
    with open(os.path.join(d, "curves.csv"), "w") as f:
        f.write("damage,algorithm,map,replicate,trial,best_safe_speed\ncombined,ite,1,1,1,0.1\n")


def results_page(dirs, root, discussion):
    args = type("A", (), {})()
    args.dirs, args.out, args.discussion = dirs, os.path.join(root, "x.md"), discussion
    args.transfer, args.commit = "", ""
    args.root, args.figures, args.options = root, False, report.DEFAULT_OPTIONS
    return results_md.page(args)


def without_data_line(text):
    return "\n".join(x for x in text.splitlines() if not x.startswith("- data: "))


# The committed folder each scratch preset is exported to: the one results_pages.py reads
FOLDER = {"paper": "paper", "safe-ite": os.path.basename(results_pages.PAGES[0]["folders"][1]), "hexapod": "hexapod"}


def check_export(tmp, root, fake):
    live = {}
    for preset in ("paper.yaml", "safe-ite.yaml", "hexapod.yaml"):
        name = FOLDER[preset.removesuffix(".yaml")]
        live[name] = os.path.join(tmp, "live", name)
        make_experiment(live[name], preset)
        files = export_results.export(live[name], os.path.join(root, "results", name), safe_ite=fake)
        want = {"runs.csv", "curves.csv.gz", "experiment.yaml", "timing.json", "algorithms.json", "log_summary.csv",
                "summary.json", "summary.md", "export.json", "maps/map1.json", "maps/map2.json",
                "maps/map1.build.json", "maps/map2.build.json"}
        check(set(files) == want, f"{name}: exported {sorted(files)}")
        check(not os.path.exists(os.path.join(root, "results", name, "logs")), f"{name}: logs exported")
        # curves.csv is committed compressed, byte for byte the same table, and one table gives one file
        gz = os.path.join(root, "results", name, "curves.csv.gz")
        with gzip.open(gz, "rb") as f, open(os.path.join(live[name], "curves.csv"), "rb") as g:
            check(f.read() == g.read(), f"{name}: curves.csv.gz is not curves.csv")
        with open(gz, "rb") as f:
            first = f.read()
        export_results.export(live[name], os.path.join(root, "results", name), safe_ite=fake)
        with open(gz, "rb") as f:
            check(f.read() == first, f"{name}: a second export changed curves.csv.gz")
        with open(os.path.join(root, "results", name, "summary.json")) as f:
            s = json.load(f)
        check(s["defaults_fingerprint"] == REGISTRY["defaults_fingerprint"], "summary.json: defaults_fingerprint")
        check(s["algorithm_titles"] == {"ite": "IT&E", "site": "sIT&E"}, f"titles: {s['algorithm_titles']}")
    exported = os.path.join(root, "results", "hexapod")
    a = hexapod_md.page(live["hexapod"], "", report.DEFAULT_OPTIONS, "")
    b = hexapod_md.page(exported, "", report.DEFAULT_OPTIONS, "")
    check(a == b, "hexapod page: the export makes another page than the experiment folder")
    a = results_page([live["paper"], live[FOLDER["safe-ite"]]], root, os.path.join(root, "none.md"))
    b = results_page([os.path.join(root, "results", FOLDER[n]) for n in ("paper", "safe-ite")], root,
                     os.path.join(root, "none.md"))
    check(without_data_line(a) == without_data_line(b), "results page: export and experiment folder differ")
    check("## Preset `paper.yaml`" in b and "Map-level effects" in b and "Per-map medians" in b,
          "results page: sections")
    check("0123456789abcdef" in b, "results page: the defaults' fingerprint")


def check_maps_from(tmp, root, fake):
    """A run whose maps and logs are gone is exported with another export's map summaries."""
    src = os.path.join(root, "results", "paper")
    gone = os.path.join(tmp, "live", "gone")
    make_experiment(gone, "paper.yaml")
    shutil.rmtree(os.path.join(gone, "logs"))
    shutil.rmtree(os.path.join(gone, "maps"))
    out = os.path.join(tmp, "export-gone")
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "export_results.py"), gone, "--out", out,
                        "--safe-ite", fake], capture_output=True, text=True)
    check(r.returncode == 1 and "not found" in r.stderr, f"no maps, no --maps-from: {r.returncode} {r.stderr}")
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "export_results.py"), gone, "--out", out,
                        "--safe-ite", fake, "--maps-from", src], capture_output=True, text=True)
    check(r.returncode == 1 and "logs" in r.stderr, f"no logs, no --without-logs: {r.returncode} {r.stderr}")
    files = export_results.export(gone, out, safe_ite=fake, maps_from=src, without_logs=True)
    check("log_summary.csv" not in files and "maps/map1.json" in files and "maps/map2.build.json" in files,
          f"--maps-from --without-logs exported {files}")
    with open(os.path.join(src, "maps", "map1.json")) as f, open(os.path.join(out, "maps", "map1.json")) as g:
        check(f.read() == g.read(), "--maps-from: map1.json is not the source's")
    # another run's maps are refused
    with open(os.path.join(gone, "experiment.yaml")) as f:
        text = f.read()
    with open(os.path.join(gone, "experiment.yaml"), "w") as f:
        f.write(text.replace("seeds: [1, 2]", "seeds: [7, 8]"))
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "export_results.py"), gone, "--out", out,
                        "--safe-ite", fake, "--maps-from", src, "--without-logs"], capture_output=True, text=True)
    check(r.returncode == 1 and "maps.seeds" in r.stderr, f"--maps-from with other maps: {r.returncode} {r.stderr}")


def check_gap_logs(tmp, fake):
    """With a gap column (an experiment with `gaps:`) the logs are under logs/<damage>+<gap>/, and
    log_summary.csv keeps the gap."""
    live = os.path.join(tmp, "live", "gaps")
    make_experiment(live, "paper.yaml")
    with open(os.path.join(live, "runs.csv")) as f:
        lines = f.read().splitlines()
    with open(os.path.join(live, "runs.csv"), "w") as f:
        f.write("\n".join([lines[0] + ",gap"] + [x + ",gap-easy" for x in lines[1:]]) + "\n")
    logs = os.path.join(live, "logs")
    for damage in os.listdir(logs):
        os.rename(os.path.join(logs, damage), os.path.join(logs, damage + "+gap-easy"))
    out = os.path.join(tmp, "export-gaps")
    export_results.export(live, out, safe_ite=fake)
    with open(os.path.join(out, "log_summary.csv")) as f:
        summary = f.read().splitlines()
    check(summary[0] == "damage,algorithm,map,replicate,best_speed,gap" and len(summary) == len(lines)
          and all(x.endswith(",gap-easy") for x in summary[1:]), f"log_summary.csv with gaps: {summary[:3]}")


def run(root, *extra):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, "results_pages.py"), "--root", root, *extra],
                          capture_output=True, text=True)


def check_pages(root):
    os.makedirs(os.path.join(root, "docs"))
    os.makedirs(os.path.join(root, "experiments"))
    with open(os.path.join(root, "experiments", "discussion.md"), "w") as f:
        f.write("People wrote this.\n")
    r = run(root)
    check(r.returncode == 0, f"results_pages.py: {r.returncode} {r.stderr}")
    for page in ("results.md", "results-hexapod.md", "results_paper_fig_maps.png", "results_safe-ite_fig_curves.png"):
        check(os.path.exists(os.path.join(root, "docs", page)), f"docs/{page} not written")
    with open(os.path.join(root, "docs", "results.md")) as f:
        text = f.read()
    check("People wrote this." in text and "`results/paper`" in text, "page: discussion, data folder")
    r = run(root, "--check")
    check(r.returncode == 0, f"--check after writing: {r.returncode} {r.stdout} {r.stderr}")
    # the logs and maps of a live folder beside the export do not count
    os.makedirs(os.path.join(root, "results", "paper", "logs", "combined", "ite"))
    shutil.copyfile(os.path.join(root, "results", "paper", "runs.csv"),
                    os.path.join(root, "results", "paper", "logs", "combined", "ite", "map1_rep1.jsonl"))
    r = run(root, "--check")
    check(r.returncode == 0, f"--check with logs beside: {r.stderr}")
    page = os.path.join(root, "docs", "results-hexapod.md")
    with open(page) as f:
        original = f.read()
    with open(page, "a") as f:
        f.write("edited by hand\n")
    r = run(root, "--check")
    check(r.returncode == 1 and "results-hexapod.md is stale" in r.stderr and "+edited by hand" not in r.stderr
          and "-edited by hand" in r.stderr, f"--check on an edited page: {r.returncode} {r.stderr[-400:]}")
    with open(page, "w") as f:
        f.write(original)
    runs = os.path.join(root, "results", "paper", "runs.csv")
    with open(runs) as f:
        lines = f.read().splitlines()
    cells = lines[1].split(",")
    cells[5] = "0.987"  # another best safe speed
    lines[1] = ",".join(cells)
    with open(runs, "w") as f:
        f.write("\n".join(lines) + "\n")
    r = run(root, "--check", "--page", "docs/results.md")
    check(r.returncode == 1 and "results.md is stale" in r.stderr and "summary.json (committed)" in r.stderr,
          f"--check after runs.csv changed: {r.returncode} {r.stderr[-400:]}")
    r = run(root, "--check", "--page", "docs/results-hexapod.md")
    check(r.returncode == 0, f"--page: only that page: {r.stderr}")
    shutil.rmtree(os.path.join(root, "results", FOLDER["safe-ite"]))
    r = run(root, "--check", "--page", "docs/results.md")
    check(r.returncode == 1 and f"results/{FOLDER['safe-ite']} missing" in r.stderr, f"a missing folder: {r.stderr}")
    shutil.rmtree(os.path.join(root, "results"))
    r = run(root, "--check")
    check(r.returncode == results_pages.SKIP and "skipped" in r.stdout, f"no data: {r.returncode} {r.stdout}")


def main():
    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory() as tmp:
        fake = os.path.join(tmp, "safe-ite")
        with open(fake, "w") as f:
            f.write(FAKE_SAFE_ITE % (sys.executable, REGISTRY))
        os.chmod(fake, os.stat(fake).st_mode | stat.S_IEXEC)
        root = os.path.join(tmp, "root")
        check_export(tmp, root, fake)
        check_maps_from(tmp, root, fake)
        check_gap_logs(tmp, fake)
        check_pages(root)
    for f in failures:
        print("FAIL:", f)
    print("test_results_pages:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
