#!/usr/bin/env python3
"""Does damage change which behaviours are fast and which are safe? (docs/robot.md, Measured)

Evaluates the same N random controllers (safe-ite eval --random --seed 0) on the intact robot and
under every named damage, and prints, per damage: the share valid, Spearman rank correlations of
speed and of safety (intact vs damaged, over controllers valid in both), the overlap of the fastest
10%, and how many intact-safe controllers become unsafe (and vice versa) for a threshold at the
median intact safety. Needs Debian's python3-numpy and python3-scipy (/usr/bin/python3).

usage: /usr/bin/python3 bench/sim/damage_effects.py [path/to/safe-ite] [N]
"""
import json
import subprocess
import sys

import numpy as np
from scipy.stats import spearmanr

BINARY = sys.argv[1] if len(sys.argv) > 1 else "build/apps/safe-ite"
N = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
DAMAGES = ["intact", "locked_shoulder", "locked_hip", "locked_shoulder_angled_elbow", "combined"]


def run(damage):
    out = subprocess.run([BINARY, "eval", "--random", "--count", str(N), "--threads", "2", "--json",
                          "--damage", damage], capture_output=True, text=True, check=True).stdout
    return [json.loads(line) for line in out.splitlines()]


results = {d: run(d) for d in DAMAGES}
intact = results["intact"]
ok = [i for i, r in enumerate(intact) if r["valid"]]
speed = np.array([intact[i]["speed"] for i in ok])
safety = np.array([intact[i]["safety"] for i in ok])
threshold = np.median(safety)
top = np.argsort(-speed)[: len(ok) // 10]
print(f"intact: {len(ok) / N:.1%} valid; median safety {threshold:.3f} BW; fastest 10%: mean safety "
      f"{safety[top].mean():.3f} BW, {np.mean(safety[top] > threshold):.0%} above the median; "
      f"corr(speed, safety) all {np.corrcoef(speed, safety)[0, 1]:.2f}, fastest 10% "
      f"{np.corrcoef(speed[top], safety[top])[0, 1]:.2f}")
edges = [1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.4]
bins = []
for lo, hi in zip(edges[:-1], edges[1:]):
    inside = (safety >= lo) & (safety < hi)
    best = speed[inside].max() if inside.any() else float("nan")
    bins.append(f"{lo:.1f}-{hi:.1f} BW: {best:.3f} (n={inside.sum()})")
print("intact best speed (m/s) per safety bin: " + "; ".join(bins))
print("| damage | valid | speed rank corr | safety rank corr | fastest-10% overlap | safe -> unsafe | "
      "unsafe -> safe | best speed (m/s) | best safe speed (m/s) |")
print("|---|---|---|---|---|---|---|---|---|")
for d in DAMAGES[1:]:
    res = results[d]
    both = [i for i in ok if res[i]["valid"]]
    a = np.array([intact[i]["speed"] for i in both])
    b = np.array([res[i]["speed"] for i in both])
    sa = np.array([intact[i]["safety"] for i in both])
    sb = np.array([res[i]["safety"] for i in both])
    safe_a, safe_b = sa <= threshold, sb <= threshold
    top_a = set(np.argsort(-a)[: len(both) // 10])
    top_b = set(np.argsort(-b)[: len(both) // 10])
    print(f"| {d} | {sum(r['valid'] for r in res) / N:.1%} | {spearmanr(a, b)[0]:.2f} | "
          f"{spearmanr(sa, sb)[0]:.2f} | {len(top_a & top_b) / len(top_a):.0%} | "
          f"{(safe_a & ~safe_b).sum() / safe_a.sum():.0%} | {(~safe_a & safe_b).sum() / (~safe_a).sum():.0%} | "
          f"{a.max():.3f} -> {b.max():.3f} | {a[safe_a].max():.3f} -> {b[safe_b].max():.3f} |")
