#!/usr/bin/python3
"""Regenerates docs/results*.md from the committed data in results/<preset>/, or checks them.

Each page of PAGES is made by its script (results_md.py, hexapod_md.py, benchmark_md.py) from the exported files of
its folders only (scripts/export_results.py: runs.csv, summary.json, experiment.yaml, timing.json,
algorithms.json, map summaries, ...): the folders are first copied, export files only, into a
scratch tree, so that the logs and maps an experiment folder may also hold cannot change the page,
and a checkout of the repository makes the same page.

  results_pages.py            write every page whose folders are all present (and its figures)
  results_pages.py --check    exit 1 if a committed page, or a folder's summary.json, differs from
                              what the scripts make of the committed data (the lines that differ
                              are printed); exit 77 ("skipped") if no page has its data
Options: --root DIR (the source tree; default this script's), --page PAGE (only this page).
A page with some but not all of its folders is an error (the committed data is incomplete).
"""
import argparse
import difflib
import os
import shutil
import sys
import tempfile
import types

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import export_results  # noqa: E402  (same folder)
import report  # noqa: E402  (same folder)

SKIP = 77  # CTest SKIP_RETURN_CODE
# The pages made from committed data: the page, its generator, its folders (in the page's order)
# and the people-written text it includes.
PAGES = [
    # safe-ite.yaml's runs on the paper preset's maps: the two presets compared on the same maps (its own
    # maps became CMA-MAE's in 2026-12; results/safe-ite holds that run, docs/performance.md reports it)
    {"page": "docs/results.md", "script": "results_md", "folders": ["results/paper", "results/safe-ite-map-elites-30k"],
     "discussion": "experiments/discussion.md", "preface": "experiments/results-preface.md"},
    {"page": "docs/results-hexapod.md", "script": "hexapod_md", "folders": ["results/hexapod"],
     "discussion": "experiments/hexapod-discussion.md"},
    # docs/benchmark.md's development half: the first folder is the run, the others its sensitivity runs
    {"page": "docs/results-development.md", "script": "benchmark_md",
     "folders": ["results/benchmark-dev"] + [f"results/sensitivity-{c}" for c in (
         "threshold-p30", "threshold-p70", "constraint-scale-0.1", "constraint-scale-1", "length-scale-0.05",
         "length-scale-0.2")],
     "discussion": "experiments/benchmark-dev-discussion.md"},
    # docs/benchmark.md's headline: the held-out run, MO-IT&E at 20 BW on the same maps, the development run
    {"page": "docs/results-benchmark.md", "script": "benchmark_md", "mode": "heldout",
     "folders": ["results/benchmark", "results/benchmark-moite-20bw", "results/benchmark-dev"],
     "discussion": "experiments/benchmark-discussion.md"},
]


def present(root, folder):
    return os.path.isfile(os.path.join(root, folder, "runs.csv"))


def mirror(root, spec, scratch):
    """A scratch source tree with the export files of the page's folders and its discussion."""
    for folder in spec["folders"]:
        export_results.copy_export(os.path.join(root, folder), os.path.join(scratch, folder))
    for text in (spec["discussion"], spec.get("preface")):
        src = os.path.join(root, text) if text else ""
        if src and os.path.exists(src):
            os.makedirs(os.path.dirname(os.path.join(scratch, text)), exist_ok=True)
            shutil.copyfile(src, os.path.join(scratch, text))


def make_page(spec, scratch, figures_dir=None):
    """The page's text, made from the scratch tree; its figures drawn into figures_dir if given."""
    dirs = [os.path.join(scratch, f) for f in spec["folders"]]
    discussion = os.path.join(scratch, spec["discussion"])
    out = os.path.join(figures_dir or os.path.join(scratch, os.path.dirname(spec["page"])),
                       os.path.basename(spec["page"]))
    if spec["script"] == "results_md":
        import results_md
        preface = os.path.join(scratch, spec["preface"]) if spec.get("preface") else ""
        args = types.SimpleNamespace(dirs=dirs, out=out, discussion=discussion, transfer="", commit="", root=scratch,
                                     figures=figures_dir is not None, options=report.DEFAULT_OPTIONS, preface=preface)
        return results_md.page(args)
    if spec["script"] == "hexapod_md":
        import hexapod_md
        return hexapod_md.page(dirs[0], "", report.DEFAULT_OPTIONS, discussion)
    if spec["script"] == "benchmark_md":
        import benchmark_md
        if spec.get("mode") == "heldout":  # folders: the held-out run, MO-IT&E at 20 BW, the development run
            args = types.SimpleNamespace(heldout=dirs[0], moite_20bw=dirs[1], dev=dirs[2], sensitivity=[])
        else:  # folders: the development run, then its sensitivity runs
            args = types.SimpleNamespace(dev=dirs[0], sensitivity=dirs[1:], heldout="", moite_20bw="")
        args.out, args.discussion, args.root, args.figures = out, discussion, scratch, figures_dir is not None
        return benchmark_md.page(args)
    raise ValueError(f"unknown page script {spec['script']!r}")


def summary_differences(root, folder, scratch):
    """The diff of the folder's committed summary.json against report.py's recomputation ([] if equal)."""
    path = os.path.join(root, folder, "summary.json")
    want = report.summary_json_text(report.summarize_folder(os.path.join(scratch, folder))[1])
    have = open(path).read() if os.path.exists(path) else ""
    if have == want:
        return []
    return list(difflib.unified_diff(have.splitlines(), want.splitlines(), f"{folder}/summary.json (committed)",
                                     f"{folder}/summary.json (from the data)", n=1, lineterm=""))


def page_differences(root, spec, text):
    path = os.path.join(root, spec["page"])
    have = open(path).read() if os.path.exists(path) else ""
    if have == text:
        return []
    return list(difflib.unified_diff(have.splitlines(), text.splitlines(), f"{spec['page']} (committed)",
                                     f"{spec['page']} (from the data)", n=1, lineterm=""))


def selected(root, only):
    """The pages to make: [(spec, status)], status "ok", "absent" (no folder) or the missing folders."""
    out = []
    for spec in PAGES:
        if only and spec["page"] != only:
            continue
        have = [f for f in spec["folders"] if present(root, f)]
        missing = [f for f in spec["folders"] if f not in have]
        out.append((spec, "ok" if not missing else "absent" if not have else missing))
    return out


def run(root, check, only=""):
    """Writes (or checks) the pages; returns the exit code."""
    pages = selected(root, only)
    if only and not pages:
        print(f"results_pages: error: no page {only!r} (pages: {', '.join(p['page'] for p in PAGES)})",
              file=sys.stderr)
        return 2
    code, done = 0, 0
    for spec, status in pages:
        if status == "absent":
            print(f"results_pages: {spec['page']}: skipped: no committed data ({', '.join(spec['folders'])})")
            continue
        if status != "ok":
            print(f"results_pages: error: {spec['page']}: {', '.join(status)} missing (it is made from "
                  f"{', '.join(spec['folders'])})", file=sys.stderr)
            code = 1
            continue
        with tempfile.TemporaryDirectory(prefix="results_pages.") as scratch:
            mirror(root, spec, scratch)
            if check:
                diff = page_differences(root, spec, make_page(spec, scratch))
                for folder in spec["folders"]:
                    diff += summary_differences(root, folder, scratch)
                if diff:
                    print(f"results_pages: {spec['page']} is stale: it differs from what "
                          f"scripts/results_pages.py makes of {', '.join(spec['folders'])}:", file=sys.stderr)
                    print("\n".join(diff[:80]), file=sys.stderr)
                    code = 1
                else:
                    print(f"results_pages: {spec['page']}: up to date with {', '.join(spec['folders'])}")
            else:
                text = make_page(spec, scratch, figures_dir=os.path.dirname(os.path.join(root, spec["page"])))
                with open(os.path.join(root, spec["page"]), "w") as f:
                    f.write(text)
                for folder in spec["folders"]:
                    _, summary, _ = report.summarize_folder(os.path.join(scratch, folder))
                    with open(os.path.join(root, folder, "summary.json"), "w") as f:
                        f.write(report.summary_json_text(summary))
                    with open(os.path.join(root, folder, "summary.md"), "w") as f:
                        f.write(report.markdown(summary))
                print(f"results_pages: wrote {spec['page']} from {', '.join(spec['folders'])}")
        done += 1
    if done == 0 and code == 0:
        print("results_pages: skipped: no results/<preset>/ folder holds the data of a page")
        return SKIP
    return code


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="compare instead of writing")
    ap.add_argument("--root", default=os.path.dirname(HERE), help="the source tree (default: this script's)")
    ap.add_argument("--page", default="", help="only this page (e.g. docs/results.md)")
    args = ap.parse_args()
    sys.exit(run(os.path.abspath(args.root), args.check, args.page))


if __name__ == "__main__":
    main()
