# The h5py example of docs/archive-format.md (kept identical; run by the ctest qd_h5py_snippet).
import sys
import h5py


def text(v):  # fixed-length strings read as bytes
    return v.decode() if isinstance(v, bytes) else str(v)


with h5py.File(sys.argv[1], "r") as f:
    assert text(f.attrs["format"]) == "safe-ite-map" and f.attrs["format_version"] == 2
    names = [text(n) for n in f["grid/names"][:]]
    bins = f["grid/bins"][:]
    elites = f["elites"]
    objective = elites["objective"][:]                 # (n,)
    descriptor = elites["descriptor"][:]               # (n, len(names))
    measure_names = [text(n) for n in elites["measures"].attrs["names"]]
    measures = dict(zip(measure_names, elites["measures"][:].T))
    solution = elites["solution"][:]                   # (n, solution_dim)
    meta = f["metadata"]
    print("grid:", dict(zip(names, bins)), "cells:", f["grid"].attrs["num_cells"])
    print("elites:", len(objective), "best objective:", objective.max())
    print("measures:", {k: float(v.mean()) for k, v in measures.items()})
    print("seed:", meta.attrs["seed"], "evaluations:", meta.attrs["evaluations"],
          "version:", text(meta.attrs["software_version"]))
    print("safety_threshold:", meta["extra"].attrs["safety_threshold"])
