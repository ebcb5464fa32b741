#!/usr/bin/python3
# -*- coding: utf-8 -*-
"""Contact forces and footfalls of one gait, from a step trace written by safe-ite (render/eval).

Usage: /usr/bin/python3 scripts/gait_plot.py TRACE.json OUT.png
       /usr/bin/python3 scripts/gait_plot.py TRACE.json --raw OUT.rgb   (for video strips)

Upper panel: the summed normal force of all robot-ground contacts at every control step, in body
weights, with the safety statistic (the 95th percentile over the episode, dashed) and the map's
safety threshold (red) when the trace names one. Lower panel: the gait diagram (footfall plot),
one row per contact group, a bar wherever the limb touches the floor, with its contact fraction.

TRACE.json: StepTrace::to_json() (dt, body_weight, safety_percentile, groups, force_bw, contacts,
speed, safety) plus optional "threshold", "title", "width" and "height" (pixels, default 900x500).
With --raw the picture is written as raw 8-bit RGB rows (width x height x 3 bytes) and
OUT.rgb.json gives its size and the pixel columns of t = 0 and of the end of the episode.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def short(group):
    """Row label of a contact group: its initials (left_arm -> LA, right_front -> RF)."""
    return "".join(w[0] for w in group.split("_") if w).upper() or group


def runs(bits):
    """(start, length) of each run of '1' in a 0/1 string."""
    x = np.frombuffer(bits.encode(), dtype=np.uint8) == ord("1")
    edges = np.diff(np.concatenate(([0], x.astype(np.int8), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return list(zip(starts, ends - starts))


def draw(trace):
    width, height = int(trace.get("width", 900)), int(trace.get("height", 500))
    if width < 100 or height < 60:
        sys.exit(f"gait_plot: a {width}x{height} picture is too small (at least 100x60)")
    dpi = 100
    scale = min(1.0, height / 500.0) ** 0.5
    plt.rcParams.update({"font.size": 9 * scale, "axes.linewidth": 0.6})
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(width / dpi, height / dpi), dpi=dpi, sharex=True,
                                      gridspec_kw={"height_ratios": [1.6, 1]})
    dt = float(trace["dt"])
    force = np.asarray(trace["force_bw"], dtype=float)
    t = (np.arange(len(force)) + 1) * dt
    end = max(float(trace.get("seconds", 0.0)), len(force) * dt, dt)
    top.plot(t, force, color="#333333", lw=0.7)
    pct = int(round(100 * float(trace["safety_percentile"])))
    if trace.get("safety") is not None:
        top.axhline(trace["safety"], color="#1f5fa8", ls="--", lw=1.0,
                    label=f"safety ({pct}th percentile) {trace['safety']:.2f} BW")
    if trace.get("threshold") is not None:
        top.axhline(trace["threshold"], color="#d62728", lw=1.2, label=f"threshold {trace['threshold']:.2f} BW")
    top.set_ylabel("contact force (BW)")
    top.set_ylim(bottom=0)
    top.legend(loc="upper right", fontsize=8 * scale, frameon=False, ncol=2)
    if trace.get("title"):
        top.set_title(trace["title"], fontsize=10 * scale)
    groups = trace["groups"]
    for row, name in enumerate(groups):
        bits = trace["contacts"][name]
        bars = [(s * dt, n * dt) for s, n in runs(bits)]
        y = len(groups) - 1 - row
        bottom.broken_barh(bars, (y - 0.35, 0.7), color="#222222")
        share = bits.count("1") / max(1, len(bits))
        bottom.text(end * 1.005, y, f"{share:.2f}", va="center", fontsize=8 * scale)
    bottom.set_yticks(range(len(groups)))
    bottom.set_yticklabels([short(g) for g in reversed(groups)])
    bottom.set_ylim(-0.6, len(groups) - 0.4)
    bottom.set_xlim(0, end)
    bottom.set_xlabel("time (s)")
    fig.subplots_adjust(left=0.09, right=0.95, top=0.9 if trace.get("title") else 0.96, bottom=0.14, hspace=0.12)
    return fig, bottom, end


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace", help="step trace (JSON)")
    ap.add_argument("out", nargs="?", help="PNG file")
    ap.add_argument("--raw", help="write raw RGB rows here instead of a PNG (and OUT.json with the layout)")
    args = ap.parse_args()
    if (args.out is None) == (args.raw is None):
        sys.exit("gait_plot: give OUT.png or --raw OUT.rgb")
    with open(args.trace) as f:
        trace = json.load(f)
    fig, axis, end = draw(trace)
    if args.out:
        fig.savefig(args.out, dpi=100, metadata={"Software": None})
        return
    fig.canvas.draw()
    rgba = np.asarray(fig.canvas.buffer_rgba())
    rgba[:, :, :3].tofile(args.raw)
    x0 = float(axis.transData.transform((0.0, 0.0))[0])
    x1 = float(axis.transData.transform((end, 0.0))[0])
    with open(args.raw + ".json", "w") as f:
        json.dump({"width": rgba.shape[1], "height": rgba.shape[0], "x_start": x0, "x_end": x1, "seconds": end}, f)


if __name__ == "__main__":
    main()
