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


def section(exp_dir, out_dir, stem, copy=True, label=None):
    """Markdown lines (empty if DIR has no videos/index.json). With `copy`, the clips and plots that
    DIR/videos holds are copied to OUT_DIR/STEM_videos/ (an exported folder keeps only index.json:
    its clips are the ones already beside the page)."""
    index_path = os.path.join(exp_dir, "videos", "index.json")
    if not os.path.exists(index_path):
        return []
    with open(index_path) as f:
        index = json.load(f)
    label = label or {"site": "sIT&E", "ite": "IT&E"}.get
    target = os.path.join(out_dir, f"{stem}_videos")
    L = ["## The gaits", "",
         "Per damage, the best safe gait sIT&E found and the best (fastest) gait IT&E found, replayed "
         "without noise, each beside its contact forces (safety statistic dashed, threshold red) and footfall "
         "diagram (`safe-ite videos`, docs/rendering.md).", "",
         "| damage | gait | logged speed (m/s) | safe in its trial | clip | contact forces |",
         "|---|---|---|---|---|---|"]
    for e in index:
        for key in ("video", "plot"):
            src = os.path.join(exp_dir, "videos", e[key])
            if copy and os.path.exists(src):
                os.makedirs(target, exist_ok=True)
                shutil.copyfile(src, os.path.join(target, e[key]))
        name = f"{label(e['algorithm']) or e['algorithm']} {e['role']}"
        link = f"{stem}_videos"
        L.append(f"| {e['damage']} | {name} | {e['logged_speed']:.3f} | {'yes' if e['logged_safe'] else 'no'} "
                 f"| ![{name}]({link}/{e['video']}) | ![forces]({link}/{e['plot']}) |")
    L.append("")
    return L


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    print("\n".join(section(*sys.argv[1:])))
