"""A safe-ite map (HDF5, docs/archive-format.md) read with h5py: the one reader of the scripts.

scripts/map_heatmap.py, scripts/map_report.py, scripts/hexapod_md.py and
scripts/convert_archive_v1.py read maps through it; the schema (the objects' names, which are
grid-only or CVT-only, text as fixed-length bytes) is written here once, as
src/qd/archive_file.cpp writes it once for C++. It needs Debian's python3-h5py and python3-numpy,
not the compiled safeite module; it is installed with the scripts (share/safe-ite/scripts).
It does not verify the content checksum (safe-ite's loader does).

    import map_file
    with map_file.open_map("maps/map1.h5") as m:
        m.names, m.bins, m.objectives, m.measure("safety"), m.threshold
        grid = m.dense(m.objectives)       # grid maps: shape m.bins, NaN = empty cell
        per_cell = m.per_cell(m.objectives)  # either type: one value per cell, NaN = empty

Arrays are read when first used, so a script pays only for what it reads.
"""
import functools

import h5py
import numpy as np

FORMAT = "safe-ite-map"
VERSIONS = (2, 3, 4)  # what safe-ite reads (src/qd/archive_file.cpp); 1 only for the converter


class MapError(ValueError):
    """Not a safe-ite map, or one this reader cannot read; the message names the file."""


def text(value):
    """Text of a fixed-length string attribute or element (h5py reads them as bytes)."""
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


def _texts(values):
    return [text(v) for v in values]


class MapFile:
    """An open safe-ite map. Use it in a `with` block, or call close()."""

    def __init__(self, path, versions=VERSIONS):
        self.path = str(path)
        try:
            self.h5 = h5py.File(self.path, "r")
        except FileNotFoundError:
            raise MapError(f"{self.path}: no such file") from None
        except OSError as e:
            raise MapError(f"{self.path}: not an HDF5 file ({e})") from None
        try:
            fmt = text(self.h5.attrs.get("format", ""))
            if fmt != FORMAT:
                raise MapError(f"{self.path}: not a safe-ite map (format attribute is {fmt!r})")
            self.version = int(self.h5.attrs.get("format_version", -1))
            if self.version not in versions:
                raise MapError(f"{self.path}: archive format version {self.version} "
                               f"(this reads version {' or '.join(map(str, versions))})")
        except BaseException:
            self.h5.close()
            raise

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        self.h5.close()

    def _dataset(self, name):
        if name not in self.h5:
            raise MapError(f"{self.path}: no dataset '/{name}' (docs/archive-format.md)")
        return self.h5[name][()]

    # The cells (/grid): either type.
    @functools.cached_property
    def archive_type(self):
        """'grid' or 'cvt' (a version-2 file has no archive_type and is a grid)."""
        return text(self.h5["grid"].attrs.get("archive_type", "grid"))

    @property
    def is_cvt(self):
        return self.archive_type == "cvt"

    @functools.cached_property
    def names(self):
        """The descriptor dimensions' names, in grid order."""
        return _texts(self._dataset("grid/names"))

    @functools.cached_property
    def lower(self):
        return self._dataset("grid/lower")

    @functools.cached_property
    def upper(self):
        return self._dataset("grid/upper")

    @functools.cached_property
    def bins(self):
        """Bins per dimension (int array); None for a CVT map."""
        return None if self.is_cvt else self._dataset("grid/bins").astype(int)

    @functools.cached_property
    def centroids(self):
        """(num_cells, d) centroids of a CVT map, row i = cell i; None for a grid."""
        return self._dataset("grid/centroids") if self.is_cvt else None

    @functools.cached_property
    def num_cells(self):
        return int(self.h5["grid"].attrs["num_cells"])

    @functools.cached_property
    def measure_names(self):
        return _texts(self._dataset("grid/measure_names"))

    # The elites (/elites): rows in the order in which the cells were first filled.
    @functools.cached_property
    def cells(self):
        return self._dataset("elites/cell").astype(np.int64)

    @functools.cached_property
    def coords(self):
        """(n, d) bin index per dimension of a grid map; None for a CVT map."""
        return None if self.is_cvt else self._dataset("elites/coords").astype(np.int64)

    @functools.cached_property
    def descriptors(self):
        return self._dataset("elites/descriptor")

    @functools.cached_property
    def objectives(self):
        return self._dataset("elites/objective")

    @functools.cached_property
    def measures(self):
        """(n, m) measures, columns in measure_names order."""
        return self._dataset("elites/measures")

    @functools.cached_property
    def solutions(self):
        return self._dataset("elites/solution")

    def __len__(self):
        return len(self.objectives)

    def measure(self, name):
        """One measure's column; MapError listing the measures when the map has no such measure."""
        if name not in self.measure_names:
            raise MapError(f"{self.path}: no measure '{name}' (measures: {', '.join(self.measure_names) or 'none'})")
        return self.measures[:, self.measure_names.index(name)]

    def has_measure(self, name):
        return name in self.measure_names

    # The metadata (/metadata).
    @functools.cached_property
    def metadata(self):
        """The /metadata attributes (seed, evaluations, config_yaml, ...), text decoded."""
        return {k: text(v) if isinstance(v, bytes) else v for k, v in self.h5["metadata"].attrs.items()}

    @functools.cached_property
    def extra(self):
        """/metadata/extra: free-form values such as safety_threshold."""
        if "extra" not in self.h5["metadata"]:
            return {}
        return {k: text(v) if isinstance(v, bytes) else v for k, v in self.h5["metadata/extra"].attrs.items()}

    @property
    def threshold(self):
        """The map's safety_threshold (float), or None."""
        value = self.extra.get("safety_threshold")
        return None if value is None else float(value)

    # Values per cell.
    def dense(self, values):
        """A grid map's values on its grid: an array of shape bins, NaN in empty cells."""
        if self.is_cvt:
            raise MapError(f"{self.path}: a CVT map has no bins (use per_cell)")
        grid = np.full(tuple(self.bins), np.nan)
        if len(values):
            grid[tuple(self.coords.T)] = values
        return grid

    def per_cell(self, values):
        """One value per cell (num_cells), NaN in empty cells; either archive type."""
        out = np.full(self.num_cells, np.nan)
        if len(values):
            out[self.cells] = values
        return out


def open_map(path, versions=VERSIONS):
    """Opens a safe-ite map for reading (MapError when it is not one this reader reads)."""
    return MapFile(path, versions)
