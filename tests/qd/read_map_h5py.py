# The h5py example of docs/archive-format.md (kept identical; run by the ctest qd_h5py_snippet).
import sys
import h5py

with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["format"] == "safe-ite-map" and f.attrs["format_version"] == 1
    names = [n.decode() if isinstance(n, bytes) else n for n in f["grid/names"][:]]
    bins = f["grid/bins"][:]
    elites = f["elites"]
    objective = elites["objective"][:]                 # (n,)
    descriptor = elites["descriptor"][:]               # (n, len(names))
    measures = dict(zip(elites["measures"].attrs["names"], elites["measures"][:].T))
    solution = elites["solution"][:]                   # (n, solution_dim)
    meta = f["metadata"]
    print("grid:", dict(zip(names, bins)), "cells:", f["grid"].attrs["num_cells"])
    print("elites:", len(objective), "best objective:", objective.max())
    print("measures:", {k: float(v.mean()) for k, v in measures.items()})
    print("seed:", meta.attrs["seed"], "evaluations:", meta.attrs["evaluations"],
          "version:", meta.attrs["software_version"])
    print("safety_threshold:", meta["extra"].attrs["safety_threshold"])
