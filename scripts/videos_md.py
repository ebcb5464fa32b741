#!/usr/bin/python3
# -*- coding: utf-8 -*-
"""The "Gaits" section of a results page: the clips and force plots that `safe-ite videos DIR` wrote
into DIR/videos/ (index.json), copied beside the results file so that its links work anywhere.

Used by scripts/results_md.py when DIR/videos/index.json exists; on its own:
  /usr/bin/python3 scripts/videos_md.py DIR OUT_FOLDER STEM   (prints the Markdown section)
"""
import json
import os
import shutil
import sys


def section(exp_dir, out_dir, stem):
    """Markdown lines (empty if DIR has no videos); copies the files to OUT_DIR/STEM_videos/."""
    index_path = os.path.join(exp_dir, "videos", "index.json")
    if not os.path.exists(index_path):
        return []
    with open(index_path) as f:
        index = json.load(f)
    target = os.path.join(out_dir, f"{stem}_videos")
    os.makedirs(target, exist_ok=True)
    L = ["## The gaits", "",
         "Per damage, the best safe gait sIT&E found and the best (fastest) gait IT&E found, replayed "
         "without noise, each beside its contact forces (safety statistic dashed, threshold red) and footfall "
         "diagram (`safe-ite videos`, docs/rendering.md).", "",
         "| damage | gait | logged speed (m/s) | safe in its trial | clip | contact forces |",
         "|---|---|---|---|---|---|"]
    for e in index:
        for key in ("video", "plot"):
            shutil.copyfile(os.path.join(exp_dir, "videos", e[key]), os.path.join(target, e[key]))
        name = ("sIT&E " if e["algorithm"] == "site" else "IT&E ") + e["role"]
        link = f"{stem}_videos"
        L.append(f"| {e['damage']} | {name} | {e['logged_speed']:.3f} | {'yes' if e['logged_safe'] else 'no'} "
                 f"| ![{name}]({link}/{e['video']}) | ![forces]({link}/{e['plot']}) |")
    L.append("")
    return L


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    print("\n".join(section(*sys.argv[1:])))
