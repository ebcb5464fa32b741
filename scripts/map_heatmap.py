#!/usr/bin/python3
# -*- coding: utf-8 -*-
"""Nested 2-D heatmap of a safe-ite map (HDF5, docs/archive-format.md); colour = objective.

Usage: /usr/bin/python3 scripts/map_heatmap.py MAP.h5 OUT.png [--title TEXT] [--measure NAME]
                                                [--dims X,Y]

Layout (as in Cully et al. 2015, Nature, Fig. 3): dimensions 1 and 2 of the grid index an outer
grid of blocks (dim 1 along x, dim 2 along y), dimensions 3 and 4 the cells inside each block (dim 3
along x, dim 4 along y); thick lines separate the blocks. A 1-D grid is drawn as one row, 2-D as a
plain heatmap, 3-D with dim 3 nested along x.
With 5 dimensions (e.g. 4 contact fractions + safety) the figure has one panel per bin of dim 5
plus a first panel with the best objective over all of its bins, so that both "where is the map
filled" and "how does it change with safety" are visible at a glance. Dimensions beyond the 5th
are reduced by their maximum. Empty cells are light grey. --measure NAME colours by a measure
instead of the objective.

A CVT map (format version 3, archive_type "cvt") has no bins: it is drawn as pyribs'
cvt_archive_heatmap draws one, a Voronoi diagram of the centroids (scipy.spatial.Voronoi), here of
their projection onto 2 dimensions (--dims X,Y by name, default the first two; a 1-D CVT map uses
its only dimension twice), each region coloured by its cell's elite, empty regions light grey,
black dots at the filled cells' centroids. Distances are the archive's (each dimension divided by
its range, docs/archive-format.md), so a 2-D map's regions are its cells even on unequal ranges.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import map_file  # noqa: E402  (same folder: the map reader)

EMPTY = "#e6e6e6"  # the colour of an empty cell
CMAP = "viridis"   # colour = value, from the smallest value of the map to the largest


def elite_values(m, measure):
    return m.measure(measure) if measure else m.objectives


def draw_cvt(a, m, label):
    """The Voronoi diagram of the centroids projected onto 2 dimensions (as pyribs does)."""
    from scipy.spatial import Voronoi  # noqa: E402 (only CVT maps need scipy)
    names, lower, upper, centroids = m.names, m.lower, m.upper, m.centroids
    cell_value = m.per_cell(elite_values(m, a.measure))
    dims = a.dims.split(",") if a.dims else names[:2]
    if len(dims) == 1:
        dims = dims * 2
    for n in dims:
        if n not in names:
            sys.exit(f"{a.map}: --dims: no dimension '{n}' (dimensions: {', '.join(names)})")
    if len(dims) != 2:
        sys.exit("--dims: expected two dimension names, X,Y")
    ix, iy = names.index(dims[0]), names.index(dims[1])
    lo, hi = np.array([lower[ix], lower[iy]]), np.array([upper[ix], upper[iy]])
    pts = centroids[:, [ix, iy]]
    # The regions of the archive's rule: distances with each dimension divided by its range
    # (docs/archive-format.md), so the diagram is made in [0, 1]^2 and scaled back to the axes' units.
    # Four far points close every region of the real centroids; the axes clip them to the box.
    far = 0.5 + 10 * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])
    vor = Voronoi(np.vstack([(pts - lo) / (hi - lo), far]), qhull_options="Qbb Qc QJ" if ix == iy else "Qbb Qc")
    vertices = lo + vor.vertices * (hi - lo)
    finite = cell_value[np.isfinite(cell_value)]
    vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    cmap = plt.get_cmap(CMAP)
    fig, ax = plt.subplots(figsize=(6.4, 5.6), constrained_layout=True)
    for i in range(len(pts)):
        region = vor.regions[vor.point_region[i]]
        if not region or -1 in region:
            continue
        v = cell_value[i]
        colour = EMPTY if not np.isfinite(v) else cmap((v - vmin) / (vmax - vmin) if vmax > vmin else 0.5)
        ax.fill(*vertices[region].T, facecolor=colour, edgecolor="black", linewidth=0.3)
    filled = np.isfinite(cell_value)
    ax.plot(pts[filled, 0], pts[filled, 1], "k.", markersize=1.5)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_xlabel(dims[0])
    ax.set_ylabel(dims[1])
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=matplotlib.colors.Normalize(vmin, vmax))
    fig.colorbar(sm, ax=ax, label=label)
    title = a.title or f"{a.map}: {int(filled.sum())} of {len(pts)} CVT cells filled"
    if len(names) > 2:
        title += f"\n(centroids projected onto {dims[0]}, {dims[1]})"
    ax.set_title(title, fontsize=9)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


def load(m, measure):
    return m.names, [int(b) for b in m.bins], m.lower, m.upper, m.dense(elite_values(m, measure))


def nanmax(a, axis):
    with np.errstate(all="ignore"):
        out = np.nanmax(np.where(np.isnan(a), -np.inf, a), axis=axis)
    return np.where(np.isneginf(out), np.nan, out)


def nested_image(grid4):
    """(b1, b2, b3, b4) -> image rows = b2*b4 (y), cols = b1*b3 (x); origin at the bottom left."""
    b1, b2, b3, b4 = grid4.shape
    return grid4.transpose(1, 3, 0, 2).reshape(b2 * b4, b1 * b3)


def as4(grid):
    while grid.ndim < 4:
        grid = grid[..., np.newaxis] if grid.ndim != 1 else grid[:, np.newaxis]
    return grid


def draw_panel(ax, grid4, names, bins, lower, upper, vmin, vmax, title):
    b = list(grid4.shape)
    img = nested_image(grid4)
    cmap = plt.get_cmap(CMAP).copy()
    cmap.set_bad(EMPTY)
    im = ax.imshow(np.ma.masked_invalid(img), origin="lower", cmap=cmap, vmin=vmin, vmax=vmax,
                   interpolation="nearest", aspect="auto",
                   extent=(0, img.shape[1], 0, img.shape[0]))
    if b[2] > 1:
        for i in range(1, b[0]):
            ax.axvline(i * b[2], color="black", lw=1.2)
    if b[3] > 1:
        for j in range(1, b[1]):
            ax.axhline(j * b[3], color="black", lw=1.2)
    ax.set_title(title, fontsize=9)

    def ticks(axis_len_outer, inner, k):
        width = (upper[k] - lower[k]) / bins[k]
        if inner == 1 and axis_len_outer > 8:
            # A plain axis: a few bin edges in descriptor units.
            step = math.ceil(axis_len_outer / 8)
            edges = list(range(0, axis_len_outer + 1, step))
            return edges, [f"{lower[k] + i * width:.3g}" for i in edges]
        pos = [(i + 0.5) * inner for i in range(axis_len_outer)]
        return pos, [f"{lower[k] + i * width:.2g}–{lower[k] + (i + 1) * width:.2g}" for i in range(axis_len_outer)]

    d = len(names)
    pos, labels = ticks(b[0], b[2], 0)
    ax.set_xticks(pos)
    ax.set_xticklabels(labels, fontsize=6, rotation=45 if b[0] > 4 and b[2] > 1 else 0)
    xl = f"{names[0]} (blocks)" + (f", {names[2]} (inside)" if d >= 3 else "") if d >= 3 else names[0]
    ax.set_xlabel(xl, fontsize=8)
    if d >= 2:
        pos, labels = ticks(b[1], b[3], 1)
        ax.set_yticks(pos)
        ax.set_yticklabels(labels, fontsize=6)
        ax.set_ylabel(f"{names[1]} (blocks), {names[3]} (inside)" if d >= 4 else names[1], fontsize=8)
    else:
        ax.set_yticks([])
    return im


def draw(a, m):
    label = a.measure or "objective"
    if a.measure is None and m.has_measure("speed"):
        label = "objective: speed (m/s)"
    if m.is_cvt:
        return draw_cvt(a, m, label)
    if a.dims:
        sys.exit("--dims applies to CVT maps; a grid map is drawn nested over all its dimensions")
    names, bins, lower, upper, grid = load(m, a.measure)
    d = len(bins)
    if d > 5:
        grid = nanmax(grid, axis=tuple(range(5, d)))
        names, bins = names[:5], bins[:5]
        d = 5
    finite = grid[np.isfinite(grid)]
    vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    filled = int(np.isfinite(grid).sum())
    title = a.title or f"{a.map}: {filled} of {grid.size} cells filled"
    if d <= 4:
        panels = [(as4(grid), f"colour = {label}")]
    else:
        k = 4
        width = (upper[k] - lower[k]) / bins[k]
        panels = [(nanmax(grid, axis=4), f"best over all {names[4]} bins")]
        for i in range(bins[4]):
            panels.append((grid[..., i], f"{names[4]} {lower[k] + i * width:.3g}–{lower[k] + (i + 1) * width:.3g}"))
    n = len(panels)
    cols = min(n, 4)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols + 1.0, 4.0 * rows + 0.6), squeeze=False,
                             constrained_layout=True)
    im = None
    for idx, (g, t) in enumerate(panels):
        im = draw_panel(axes[idx // cols][idx % cols], as4(g), names, bins, lower, upper, vmin, vmax, t)
    for idx in range(n, rows * cols):
        axes[idx // cols][idx % cols].axis("off")
    fig.suptitle(title, fontsize=11)
    fig.colorbar(im, ax=axes.ravel().tolist(), label=label, shrink=0.8)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("map")
    p.add_argument("out")
    p.add_argument("--title", default=None)
    p.add_argument("--measure", default=None)
    p.add_argument("--dims", default=None, help="CVT maps: the two dimensions to plot, X,Y (default: the first two)")
    a = p.parse_args()
    try:
        with map_file.open_map(a.map) as m:
            draw(a, m)
    except map_file.MapError as e:
        sys.exit(f"map_heatmap.py: error: {e}")


if __name__ == "__main__":
    main()
