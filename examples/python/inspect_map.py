#!/usr/bin/python3
"""Look inside a behavior-performance map with numpy and matplotlib: coverage, the speed/safety
trade-off of its elites, and the threshold the adaptation uses.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/inspect_map.py --map maps/map1.h5 --out map.png
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import safeite  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", required=True)
    ap.add_argument("--out", default="map.png", help="figure to write (PNG)")
    args = ap.parse_args()

    m = safeite.Map.load(args.map)
    speed = m.objectives  # read-only numpy views: no copy
    safety = m.measures[:, m.measure_names.index("safety")]
    print(f"{args.map}: {len(m)} elites in {m.num_cells} cells ({100.0 * len(m) / m.num_cells:.1f}% coverage)")
    print(f"speed m/s: median {np.median(speed):.3f}, best {speed.max():.3f}")
    print(f"safety (BW): median {np.median(safety):.3f}; threshold {m.threshold}")
    if m.threshold is not None:
        safe = safety <= m.threshold
        print(f"map-safe elites: {int(safe.sum())}; best map-safe speed {speed[safe].max():.3f} m/s")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    axes[0].scatter(safety, speed, s=8, c=m.descriptors[:, 0], cmap="viridis")
    if m.threshold is not None:
        axes[0].axvline(m.threshold, color="red", lw=1, label=f"threshold {m.threshold:.2f}")
        axes[0].legend()
    axes[0].set_xlabel("safety: 95th percentile ground force (BW)")
    axes[0].set_ylabel("speed (m/s)")
    axes[0].set_title("elites (colour: left-arm contact)")
    names = [d["name"] for d in m.grid]
    axes[1].bar(names, m.descriptors.mean(axis=0))
    axes[1].set_ylabel("mean descriptor value")
    axes[1].set_title("descriptor dimensions")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print("figure:", args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
