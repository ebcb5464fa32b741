"""The scripts' map reader (scripts/map_file.py), the heatmap (scripts/map_heatmap.py, `map show
--heatmap`) and the docs report (scripts/map_report.py), on maps made here: maps with known
objectives from safeite.Map.from_arrays, and small grid and CVT maps built by `safe-ite map build`.

The heatmap is checked from its pixels: every filled cell must be a block of the colormap's colour
for its value (viridis from the map's smallest to its largest value), at the place the documented
layout gives it, and every empty cell a block of the empty colour. The layout is recomputed here
(dims 1 and 2: blocks along x and y; dims 3 and 4: cells inside a block; one panel per bin of
dim 5 after a first panel of the best over them), so a heatmap that flips or swaps axes, or scales
its colours otherwise, fails. A CVT map's Voronoi heatmap likewise: every pixel of the plot away
from region edges must have the colour of the cell the archive's nearest-centroid rule gives its
place (light grey for an empty cell), on a known 2-D map and on a built 5-D map's projection.
"""
import csv
import json
import subprocess
import sys

import h5py
import matplotlib
import numpy as np
import pytest
from scipy import ndimage

import safeite
from conftest import CLI, SCRIPTS, SRC, run_cli

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

import map_file  # noqa: E402  (scripts/, put on sys.path by conftest)

EMPTY_RGB = (230, 230, 230)  # map_heatmap.EMPTY, #e6e6e6
NAMES = ["left_arm", "right_arm", "left_leg", "right_leg", "safety"]


def known_map(path, bins, values, safety=None, threshold=None):
    """A grid map over `bins` (dimension k over [0, bins[k]]) whose cell `idx` holds the objective
    (and speed measure) values[idx] and the safety measure safety[idx] (default: 1)."""
    grid = [{"name": NAMES[k], "bins": b, "lower": 0.0, "upper": float(b)} for k, b in enumerate(bins)]
    cells = sorted(values)
    descriptors = np.array(cells, dtype=float) + 0.5  # the centre of each cell
    objectives = np.array([values[c] for c in cells])
    measures = np.column_stack([objectives, [safety[c] if safety else 1.0 for c in cells]])
    solutions = np.linspace(0.0, 1.0, 2 * len(cells)).reshape(len(cells), 2)
    m = safeite.Map.from_arrays(grid, solutions, objectives, descriptors, measures, ["speed", "safety"],
                                threshold=threshold)
    m.save(str(path))
    return m


def distinct_values(cells, rng):
    """Values that the colormap tells apart: spread evenly over [0.05, 0.45], in shuffled order."""
    v = np.linspace(0.05, 0.45, len(cells))
    rng.shuffle(v)
    return dict(zip(cells, v))


def expected_panels(bins, values):
    """The documented layout: panels of {(column, row): value or None (empty)}, row 0 at the bottom."""
    b = list(bins) + [1] * (4 - min(len(bins), 4))
    grids = []
    if len(bins) <= 4:
        grids.append(lambda idx4: values.get(idx4[:len(bins)]))
    else:
        def best(idx4):
            vs = [values[idx4 + (s,)] for s in range(bins[4]) if idx4 + (s,) in values]
            return max(vs) if vs else None
        grids.append(best)
        for s in range(bins[4]):
            grids.append(lambda idx4, s=s: values.get(idx4 + (s,)))
    panels = []
    for value_of in grids:
        panel = {}
        for idx4 in np.ndindex(*b[:4]):
            panel[(idx4[0] * b[2] + idx4[2], idx4[1] * b[3] + idx4[3])] = value_of(tuple(int(i) for i in idx4))
        panels.append(panel)
    return panels


def blobs(rgb, colour, min_area=150):
    """Centres and areas of the solid blocks of one colour (a 7x7 erosion drops text, lines, colorbar)."""
    mask = np.all(np.abs(rgb - np.array(colour)) <= 2, axis=-1)
    labels, n = ndimage.label(ndimage.binary_erosion(mask, structure=np.ones((7, 7))))
    out = []
    for i in range(1, n + 1):
        ys, xs = np.nonzero(labels == i)
        if len(xs) >= min_area:
            out.append((xs.mean(), ys.mean(), len(xs)))
    return sorted(out)  # left to right: the panels of one row


def heatmap_problems(rgb, panels, vmin, vmax):
    """What in the picture differs from the expected panels (an empty list: it is right)."""
    cmap, problems = plt.get_cmap("viridis"), []
    found = {p: {} for p in range(len(panels))}  # panel -> (col, row) -> (x, y)
    by_value = {}
    for p, panel in enumerate(panels):
        for place, v in panel.items():
            if v is not None:
                by_value.setdefault(v, []).append((p, place))
    for v, places in by_value.items():
        colour = np.round(np.array(cmap((v - vmin) / (vmax - vmin))[:3]) * 255)
        seen = blobs(rgb, colour)
        if len(seen) != len(places):
            problems.append(f"value {v:.4f}: {len(seen)} blocks of colour {colour}, expected {len(places)}")
            continue
        for (p, place), (x, y, _) in zip(sorted(places), seen):
            found[p][place] = (x, y)
    if problems:
        return problems
    fits = []
    for p, cells in found.items():
        places = np.array(list(cells.keys()), dtype=float)
        xy = np.array(list(cells.values()))
        fx, fy = np.polyfit(places[:, 0], xy[:, 0], 1), np.polyfit(places[:, 1], xy[:, 1], 1)
        worst = max(np.abs(np.polyval(fx, places[:, 0]) - xy[:, 0]).max(),
                    np.abs(np.polyval(fy, places[:, 1]) - xy[:, 1]).max())
        if worst > 2.0:
            problems.append(f"panel {p}: cells off the expected grid by up to {worst:.1f} px")
        if fx[0] < 5 or fy[0] > -5:
            problems.append(f"panel {p}: columns go {fx[0]:+.1f} px (expected to the right), rows "
                            f"{fy[0]:+.1f} px (expected upwards)")
        fits.append((fx, fy))
    if problems:
        return problems
    empties = [(p, place) for p, panel in enumerate(panels) for place, v in panel.items() if v is None]
    grey = blobs(rgb, EMPTY_RGB)
    matched = set()
    for x, y, _ in grey:
        near = [(p, place) for p, place in empties
                if abs(np.polyval(fits[p][0], place[0]) - x) < 2.0 and abs(np.polyval(fits[p][1], place[1]) - y) < 2.0]
        if len(near) != 1:
            problems.append(f"an empty-colour block at ({x:.0f}, {y:.0f}) px where no cell is empty")
        matched.update(near)
    if matched != set(empties):
        problems.append(f"empty cells not drawn in the empty colour: {sorted(set(empties) - matched)}")
    return problems


def read_rgb(png):
    return np.round(matplotlib.image.imread(str(png))[..., :3] * 255)


def heatmap(*args):
    r = subprocess.run([sys.executable, str(SCRIPTS / "map_heatmap.py"), *map(str, args)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


def test_heatmap_4d_colours_and_places(tmp_path):
    bins = (3, 2, 2, 2)  # 6 x 4 cells on the picture; no two of the 4 empty ones touch
    cells = [c for c in np.ndindex(*bins) if c not in {(0, 0, 0, 0), (2, 1, 1, 1), (1, 0, 1, 1), (2, 0, 1, 0)}]
    values = distinct_values([tuple(int(i) for i in c) for c in cells], np.random.default_rng(1))
    known_map(tmp_path / "m.h5", bins, values)
    heatmap(tmp_path / "m.h5", tmp_path / "m.png")
    rgb = read_rgb(tmp_path / "m.png")
    panels = expected_panels(bins, values)
    v = list(values.values())
    assert heatmap_problems(rgb, panels, min(v), max(v)) == []
    # The check sees a flipped or mirrored picture, and colours scaled from 0.
    assert heatmap_problems(rgb[::-1], panels, min(v), max(v)) != []
    assert heatmap_problems(rgb[:, ::-1], panels, min(v), max(v)) != []
    assert heatmap_problems(rgb, panels, 0.0, max(v)) != []


def test_heatmap_5d_panels_through_map_show(tmp_path):
    """The crawler's layout (`map show --heatmap`): the best over the safety bins, then one panel per bin."""
    bins = (2, 2, 2, 1, 3)
    rng = np.random.default_rng(2)
    cells = [tuple(int(i) for i in c) for c in np.ndindex(*bins)]
    empty = {(0, 0, 0, 0, 0), (0, 0, 0, 0, 1), (0, 0, 0, 0, 2), (1, 1, 0, 0, 1), (0, 1, 1, 0, 2), (1, 0, 1, 0, 0)}
    values = distinct_values([c for c in cells if c not in empty], rng)
    known_map(tmp_path / "m.h5", bins, values, threshold=1.5)
    r = run_cli("map", "show", tmp_path / "m.h5", "--heatmap", tmp_path / "m.png")
    assert "heatmap:" in r.stdout
    v = list(values.values())
    assert heatmap_problems(read_rgb(tmp_path / "m.png"), expected_panels(bins, values), min(v), max(v)) == []


def test_heatmap_of_a_measure(tmp_path):
    """--measure colours by that measure (here safety), not by the objective; a 2-D map is one plain panel."""
    bins = (2, 3)
    cells = [(i, j) for i in range(2) for j in range(3) if (i, j) != (1, 1)]
    rng = np.random.default_rng(3)
    values, safety = distinct_values(cells, rng), {c: 1.0 + 0.25 * k for k, c in enumerate(cells)}
    known_map(tmp_path / "m.h5", bins, values, safety=safety)
    heatmap(tmp_path / "m.h5", tmp_path / "m.png", "--measure", "safety")
    rgb = read_rgb(tmp_path / "m.png")
    assert heatmap_problems(rgb, expected_panels(bins, safety), 1.0, 2.0) == []
    assert heatmap_problems(rgb, expected_panels(bins, values), 0.05, 0.45) != []


# The CVT (Voronoi) heatmap: each region the colour of its cell's value, at the place the archive's
# nearest-centroid rule gives it (distances in units of each dimension's range, docs/archive-format.md).

def known_cvt_map(path, lower, upper, centroids, values):
    """A 2-D CVT map over [lower, upper] with these centroids (row i = cell i) and the objective
    values[i] in cell i (empty where absent), written as docs/archive-format.md lays a map out (no
    checksum: what scripts/map_file.py reads; safe-ite itself would refuse the file)."""
    cells = sorted(values)
    s = lambda xs: np.array([x.encode() for x in xs])  # noqa: E731  (fixed-length strings)
    with h5py.File(path, "w") as f:
        f.attrs["format"], f.attrs["format_version"] = np.bytes_(b"safe-ite-map"), np.int32(3)
        g = f.create_group("grid")
        g.attrs["archive_type"], g.attrs["num_cells"] = np.bytes_(b"cvt"), np.uint64(len(centroids))
        g["names"], g["lower"], g["upper"] = s(NAMES[:2]), np.array(lower, float), np.array(upper, float)
        g["centroids"], g["measure_names"] = np.array(centroids, float), s(["speed", "safety"])
        e = f.create_group("elites")
        e["cell"] = np.array(cells, dtype=np.uint64)
        e["descriptor"] = np.array([centroids[c] for c in cells], float)
        e["objective"] = np.array([values[c] for c in cells])
        e["measures"] = np.column_stack([e["objective"][()], np.ones(len(cells))])
        e["solution"] = np.full((len(cells), 2), 0.5)
        f.create_group("metadata").attrs["evaluations"] = np.uint64(len(cells))


def nearest_cells(points, centroids, lower, upper):
    """The archive's rule: the nearest centroid, each dimension divided by its range."""
    scale = np.asarray(upper, float) - np.asarray(lower, float)
    d2 = (((points[:, None, :] - centroids[None, :, :]) / scale) ** 2).sum(axis=-1)
    return d2.argmin(axis=1)


def cvt_heatmap_problems(rgb, centroids, lower, upper, values, vmin, vmax):
    """What in the Voronoi picture differs from the cells (an empty list: it is right). The data-to-pixel
    mapping is fitted from the blocks of the filled cells whose colour no other cell has (a region's
    block against the centre of the region the rule gives); then every pixel of the plot away from
    region edges, dots and the frame must have its cell's colour (light grey when it is empty)."""
    cmap, lower, upper = plt.get_cmap("viridis"), np.asarray(lower, float), np.asarray(upper, float)
    colour = {c: np.round(np.array(cmap((v - vmin) / (vmax - vmin))[:3]) * 255) for c, v in values.items()}
    # The centre of each cell's region inside the plotted box, from a fine grid of descriptors.
    u = np.linspace(0, 1, 301)
    grid = lower + np.stack(np.meshgrid(u, u), axis=-1).reshape(-1, 2) * (upper - lower)
    owner = nearest_cells(grid, centroids, lower, upper)
    places, blocks, problems = [], [], []
    for c in values:
        if any(np.abs(colour[c] - colour[o]).max() <= 6 for o in values if o != c) or (owner == c).mean() < 0.02:
            continue  # a colour another cell shares, or a region too small to find as a block
        seen = blobs(rgb, colour[c])
        if len(seen) != 1:
            problems.append(f"cell {c} (value {values[c]:.4f}): {len(seen)} blocks of colour {colour[c]}, expected 1")
            continue
        places.append(grid[owner == c].mean(axis=0))
        blocks.append(seen[0][:2])
    if problems or len(places) < 3:
        return problems or [f"only {len(places)} cells to place the picture by"]
    places, blocks = np.array(places), np.array(blocks)
    fx, fy = np.polyfit(places[:, 0], blocks[:, 0], 1), np.polyfit(places[:, 1], blocks[:, 1], 1)
    worst = max(np.abs(np.polyval(fx, places[:, 0]) - blocks[:, 0]).max(),
                np.abs(np.polyval(fy, places[:, 1]) - blocks[:, 1]).max())
    if worst > 4.0:
        problems.append(f"regions off their cells' places by up to {worst:.1f} px")
    if fx[0] < 5 or fy[0] > -5:
        problems.append(f"x goes {fx[0]:+.1f} px per unit (expected to the right), y {fy[0]:+.1f} (expected upwards)")
    if problems:
        return problems
    # Every other pixel of the box: its cell by the rule, unless a pixel 6 px away has another cell.
    (x0, x1), (y1, y0) = np.polyval(fx, [lower[0], upper[0]]), np.polyval(fy, [lower[1], upper[1]])
    ys, xs = np.mgrid[int(y0) + 6:int(y1) - 5:2, int(x0) + 6:int(x1) - 5:2]
    xs, ys = xs.ravel(), ys.ravel()

    def cells_at(px, py):
        return nearest_cells(np.column_stack([(px - fx[1]) / fx[0], (py - fy[1]) / fy[0]]), centroids, lower, upper)

    cell = cells_at(xs, ys)
    keep = np.ones(len(xs), bool)
    for dx, dy in ((6, 0), (-6, 0), (0, 6), (0, -6), (4, 4), (4, -4), (-4, 4), (-4, -4)):
        keep &= cells_at(xs + dx, ys + dy) == cell
    dots = np.column_stack([np.polyval(fx, centroids[:, 0]), np.polyval(fy, centroids[:, 1])])
    for c in values:
        keep &= np.hypot(xs - dots[c, 0], ys - dots[c, 1]) > 6
    xs, ys, cell = xs[keep], ys[keep], cell[keep]
    want = np.array([colour[c] if c in values else EMPTY_RGB for c in cell])
    wrong = np.abs(rgb[ys, xs] - want).max(axis=1) > 3
    if len(xs) < 1000 or wrong.any():
        problems.append(f"{int(wrong.sum())} of {len(xs)} pixels not their cell's colour, e.g. cells "
                        f"{sorted(set(cell[wrong].tolist()))[:8]}")
    empty_seen = {int(c) for c in set(cell.tolist()) if c not in values}
    missing = sorted(set(range(len(centroids))) - set(values) - empty_seen)
    if missing:
        problems.append(f"empty cells with no pixel checked: {missing}")
    return problems


def test_heatmap_cvt_colours_and_places(tmp_path):
    """A 2-D CVT map of 14 cells on unequal ranges (so the rule's scaled distances matter), 4 of them
    empty; the check also sees a flipped or mirrored picture and colours scaled from 0."""
    rng = np.random.default_rng(4)
    lower, upper = [0.0, 1.0], [1.0, 5.0]
    lattice = np.array([(i + 0.5, j + 0.5) for i in range(4) for j in range(4)][:14]) / 4.0
    centroids = lower + np.clip(lattice + rng.uniform(-0.08, 0.08, lattice.shape), 0.02, 0.98) * (
        np.array(upper) - lower)
    filled = [c for c in range(len(centroids)) if c not in {0, 5, 10, 13}]
    values = distinct_values(filled, rng)
    known_cvt_map(tmp_path / "m.h5", lower, upper, centroids, values)
    heatmap(tmp_path / "m.h5", tmp_path / "m.png")
    rgb = read_rgb(tmp_path / "m.png")
    v = list(values.values())
    assert cvt_heatmap_problems(rgb, centroids, lower, upper, values, min(v), max(v)) == []
    assert cvt_heatmap_problems(rgb[::-1], centroids, lower, upper, values, min(v), max(v)) != []
    assert cvt_heatmap_problems(rgb[:, ::-1], centroids, lower, upper, values, min(v), max(v)) != []
    assert cvt_heatmap_problems(rgb, centroids, lower, upper, values, 0.0, max(v)) != []
    # --dims chooses the axes: swapped, the picture is the transposed map.
    heatmap(tmp_path / "m.h5", tmp_path / "t.png", "--dims", f"{NAMES[1]},{NAMES[0]}")
    assert cvt_heatmap_problems(read_rgb(tmp_path / "t.png"), centroids[:, ::-1], lower[::-1], upper[::-1],
                                values, min(v), max(v)) == []


def test_heatmap_cvt_of_a_built_map_through_map_show(small_cvt_map_path, tmp_path):
    """The 5-D CVT map `safe-ite map build` wrote (30 centroids), through `map show --heatmap
    --heatmap-dims`: the Voronoi regions of its centroids projected onto safety and left_arm."""
    run_cli("map", "show", small_cvt_map_path, "--heatmap", tmp_path / "m.png", "--heatmap-dims", "safety,left_arm")
    with map_file.open_map(small_cvt_map_path) as m:
        dims = [m.names.index("safety"), m.names.index("left_arm")]
        cell_value = m.per_cell(m.objectives)
        centroids, lower, upper = m.centroids[:, dims], m.lower[dims], m.upper[dims]
    values = {c: v for c, v in enumerate(cell_value) if np.isfinite(v)}
    assert 3 <= len(values) < len(centroids)  # some cells are empty
    v = list(values.values())
    assert cvt_heatmap_problems(read_rgb(tmp_path / "m.png"), centroids, lower, upper, values, min(v), max(v)) == []


# The map reader (scripts/map_file.py).

def test_map_file_reads_a_known_map(tmp_path):
    bins = (3, 2)
    values = {(0, 0): 0.1, (2, 1): 0.3, (1, 0): 0.2}
    known_map(tmp_path / "m.h5", bins, values, threshold=1.25)
    with map_file.open_map(tmp_path / "m.h5") as m:
        assert (m.version, m.archive_type, m.is_cvt) == (3, "grid", False)
        assert m.names == ["left_arm", "right_arm"] and list(m.bins) == [3, 2] and m.num_cells == 6
        assert list(m.lower) == [0, 0] and list(m.upper) == [3, 2] and m.centroids is None
        assert m.measure_names == ["speed", "safety"] and m.threshold == 1.25
        grid = m.dense(m.objectives)
        assert grid.shape == (3, 2) and np.isnan(grid).sum() == 3
        for cell, v in values.items():
            assert grid[cell] == v
        assert list(m.per_cell(m.objectives)[[0, 5, 2]]) == [0.1, 0.3, 0.2]  # row-major, last dimension fastest
        np.testing.assert_array_equal(m.measure("speed"), m.objectives)
        assert len(m) == 3 and m.metadata["evaluations"] == 3
        with pytest.raises(map_file.MapError, match="no measure 'force' .measures: speed, safety."):
            m.measure("force")


@pytest.mark.parametrize("kind", ["grid", "cvt"])
def test_map_file_agrees_with_the_cpp_reader(kind, small_map_path, small_cvt_map_path):
    path = small_map_path if kind == "grid" else small_cvt_map_path
    ref = safeite.Map.load(str(path))
    with map_file.open_map(path) as m:
        assert m.archive_type == ref.archive_type == kind and m.num_cells == ref.num_cells
        assert m.names == [d["name"] for d in ref.grid] and m.measure_names == list(ref.measure_names)
        np.testing.assert_array_equal(m.cells, ref.cells)
        for a in ("objectives", "descriptors", "measures", "solutions"):
            np.testing.assert_array_equal(getattr(m, a), getattr(ref, a), err_msg=a)
        assert m.threshold == ref.threshold
        if kind == "cvt":
            np.testing.assert_array_equal(m.centroids, ref.centroids)
            assert m.bins is None and m.coords is None
            with pytest.raises(map_file.MapError, match="a CVT map has no bins"):
                m.dense(m.objectives)
        else:
            assert list(m.bins) == [d["bins"] for d in ref.grid]
            for row, cell in enumerate(m.cells):
                assert np.ravel_multi_index(tuple(m.coords[row]), tuple(m.bins)) == cell


def test_map_file_refuses_what_is_not_a_map(tmp_path):
    (tmp_path / "text.h5").write_text("not hdf5")
    with pytest.raises(map_file.MapError, match="not an HDF5 file"):
        map_file.open_map(tmp_path / "text.h5")
    with h5py.File(tmp_path / "other.h5", "w") as f:
        f.attrs["format"] = "something-else"
    with pytest.raises(map_file.MapError, match="not a safe-ite map .format attribute is 'something-else'"):
        map_file.open_map(tmp_path / "other.h5")
    with pytest.raises(map_file.MapError, match="version 1 .this reads version 2 or 3"):
        map_file.open_map(SRC / "tests/data/qd/planar_arm_v1.h5")
    with map_file.open_map(SRC / "tests/data/qd/planar_arm_v1.h5", versions=(1,)) as m:
        assert m.version == 1
    with pytest.raises(map_file.MapError, match="no such file"):
        map_file.open_map(tmp_path / "missing.h5")


# The docs report (scripts/map_report.py) against `map show --json` and `map export --csv`.

def map_report(path):
    r = subprocess.run([sys.executable, str(SCRIPTS / "map_report.py"), str(path), "--safe-ite", CLI],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def exported(path, tmp_path):
    run_cli("map", "export", path, "--csv", tmp_path / "export.csv")
    with open(tmp_path / "export.csv") as f:
        return list(csv.DictReader(f))


def table(text, header):
    """The rows of the Markdown table that starts with `header`, as lists of cells."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split("|")])
    return rows


def per_bin_rows(speeds_by_bin, lower, width, bins):
    rows = []
    for b in range(bins):
        s = speeds_by_bin.get(b, [])
        label = f"{lower + b * width:.1f}-{lower + (b + 1) * width:.1f}"
        rows.append([label, str(len(s)), f"{max(s):.3f}", f"{np.median(s):.3f}"] if s else [label, "0", "-", "-"])
    return rows


@pytest.mark.parametrize("kind", ["grid", "cvt"])
def test_map_report_says_what_map_show_says(kind, small_map_path, small_cvt_map_path, tmp_path):
    path = small_map_path if kind == "grid" else small_cvt_map_path
    text = map_report(path)
    show = json.loads(run_cli("map", "show", path, "--json").stdout)
    q = show["safety_distribution"]
    for needle in (f"{show['evaluations']} evaluations ({show['invalid_evaluations']} invalid), seed {show['seed']}",
                   f"filled cells: {show['filled_cells']} of {show['cells']} ({100 * show['coverage']:.1f}%)",
                   f"best speed {show['best_speed']:.3f} m/s",
                   f"min {q['min']:.3f}, q1 {q['q1']:.3f}, median {q['median']:.3f}, q3 {q['q3']:.3f}, "
                   f"max {q['max']:.3f}",
                   f"safety threshold: {show['safety_threshold']:.3f} BW; fastest 10% of elites: "
                   f"{100 * show['fastest_10pct_unsafe_share']:.1f}% unsafe"):
        assert needle in text
    rows = exported(path, tmp_path)
    speed = np.array([float(r["measure.speed"]) for r in rows])
    safety = np.array([float(r["measure.safety"]) for r in rows])
    thr = show["safety_threshold"]
    assert f"median elite speed {np.median(speed):.3f} m/s" in text
    assert f"best safe elite: {speed[safety <= thr].max():.3f} m/s; best unsafe elite: " \
           f"{speed[safety > thr].max():.3f} m/s" in text
    lower, upper = show["grid"][4]["lower"], show["grid"][4]["upper"]
    bins = show["grid"][4].get("bins", 12)  # a CVT map: 12 equal intervals of the descriptor
    by_bin = {}
    for r in rows:
        b = int(r["bin.safety"]) if kind == "grid" else \
            min(max(int((float(r["descriptor.safety"]) - lower) / (upper - lower) * bins), 0), bins - 1)
        by_bin.setdefault(b, []).append(float(r["measure.speed"]))
    assert table(text, "| safety bin") == per_bin_rows(by_bin, lower, (upper - lower) / bins, bins)
    with open(str(path).replace(".h5", ".stats.jsonl")) as f:
        stats = [json.loads(line) for line in f if line.strip()]
    coverage = table(text, "| evaluations")
    assert coverage[-1] == [str(stats[-1]["evaluations"]), str(stats[-1]["filled_cells"]),
                            f"{stats[-1]['qd_score']:.1f}", f"{stats[-1]['best_objective']:.3f}"]
    assert [int(r[0]) for r in coverage] == sorted({int(r[0]) for r in coverage})  # each line once
