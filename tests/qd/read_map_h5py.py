# The h5py example of docs/archive-format.md (kept identical; run by the ctests qd_h5py_snippet*).
import sys
import h5py


def text(v):  # fixed-length strings read as bytes
    return v.decode() if isinstance(v, bytes) else str(v)


with h5py.File(sys.argv[1], "r") as f:
    assert text(f.attrs["format"]) == "safe-ite-map" and f.attrs["format_version"] in (2, 3, 4)
    grid = f["grid"]
    names = [text(n) for n in grid["names"][:]]
    if text(grid.attrs.get("archive_type", "grid")) == "cvt":  # version 2 files are grids
        centroids = grid["centroids"][:]               # (num_cells, len(names)); row i = cell i
        print("cvt:", len(centroids), "centroids over", names)
    else:
        bins = grid["bins"][:]
        print("grid:", dict(zip(names, bins)), "cells:", grid.attrs["num_cells"])
    elites = f["elites"]
    objective = elites["objective"][:]                 # (n,)
    descriptor = elites["descriptor"][:]               # (n, len(names))
    measure_names = [text(n) for n in elites["measures"].attrs["names"]]
    measures = dict(zip(measure_names, elites["measures"][:].T))
    solution = elites["solution"][:]                   # (n, solution_dim)
    meta = f["metadata"]
    print("elites:", len(objective), "best objective:", objective.max())
    print("measures:", {k: float(v.mean()) for k, v in measures.items()})
    print("seed:", meta.attrs["seed"], "evaluations:", meta.attrs["evaluations"],
          "version:", text(meta.attrs["software_version"]))
    print("safety_threshold:", meta["extra"].attrs["safety_threshold"])
