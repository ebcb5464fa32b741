"""The algorithms of an experiment folder for the report scripts: their order, titles and colours.

Algorithms are registered plug-ins (`safe-ite algorithms --json`); no script keeps a list of them.
- Order: the experiment's resolved config (DIR/experiment.yaml, `algorithms:`), then any other
  algorithm of runs.csv in the registry's order, then by name.
- Titles (tables, legends): DIR/algorithms.json if the folder has one (an exported folder,
  scripts/export_results.py: the registry as it was at export, so that a page made from committed
  data does not depend on the binary at hand), else `safe-ite algorithms --json` of the binary
  found as find_safe_ite() finds it, else the names themselves.
- Colours: by the algorithm's place in the registry (so an algorithm keeps its colour across
  experiments and pages), else in the experiment's order; red is left out (the pages use it for
  thresholds and unsafe trials).
"""
import json
import os
import re
import shutil
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))

# matplotlib's tab10 without its red, then tab20's light shades without light red.
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
           "#aec7e8", "#ffbb78", "#98df8a", "#c5b0d5", "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5"]


def find_safe_ite(given=None):
    """The safe-ite binary: `given` (a path; "none": no binary), else safe-ite on PATH, else the build
    tree's, else the install prefix's (scripts in <prefix>/share/safe-ite/scripts); None if none."""
    if given:
        return None if given == "none" else given
    candidates = [shutil.which("safe-ite"), os.path.join(HERE, "..", "build", "apps", "safe-ite"),
                  os.path.join(HERE, "..", "..", "..", "bin", "safe-ite")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return None


def registry_from_binary(safe_ite, fingerprint_of=()):
    """`safe-ite algorithms --json` as a dict, None when there is no binary or it fails. With
    `fingerprint_of` (an experiment's algorithms), its defaults_fingerprint is over those: the one
    the experiment recorded."""
    if not safe_ite:
        return None
    command = [safe_ite, "algorithms", "--json"]
    if fingerprint_of:
        command += ["--fingerprint-of", ",".join(fingerprint_of)]
    try:
        r = subprocess.run(command, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return None
    if r.returncode != 0:
        return None
    try:
        return json.loads(r.stdout)
    except ValueError:
        return None


def read_registry(dir_, safe_ite=None):
    """(registry dict or None, where it came from): DIR/algorithms.json, else the binary's."""
    path = os.path.join(dir_, "algorithms.json")
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f), "algorithms.json"
    binary = find_safe_ite(safe_ite)
    reg = registry_from_binary(binary, experiment_list(dir_, "algorithms"))
    return (reg, f"`{os.path.basename(binary)} algorithms --json`") if reg else (None, "the names (no registry)")


def experiment_list(dir_, key):
    """The list `key` (algorithms, damages) of DIR/experiment.yaml, [] if absent. PyYAML when
    installed, else the flow sequence the experiment writes (`algorithms: [ite, site]`)."""
    path = os.path.join(dir_, "experiment.yaml")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        text = f.read()
    try:
        import yaml
        value = (yaml.safe_load(text) or {}).get(key) or []
        return [str(v) for v in value]
    except ImportError:
        m = re.search(rf"^{key}:\s*\[(.*)\]\s*$", text, re.M)
        return [v.strip().strip("'\"") for v in m.group(1).split(",") if v.strip()] if m else []


class Algorithms:
    """Order, titles and colours of the algorithms of one experiment folder."""

    def __init__(self, names, experiment_order=(), registry=None, source="the names (no registry)"):
        reg_names = [a["name"] for a in (registry or {}).get("algorithms", [])]
        self.titles = {a["name"]: a.get("title") or a["name"] for a in (registry or {}).get("algorithms", [])}
        self.registry_order = reg_names
        self.source = source
        self.fingerprint = (registry or {}).get("defaults_fingerprint")
        names = set(names)
        order = [a for a in experiment_order if a in names]
        order += [a for a in reg_names if a in names and a not in order]
        order += sorted(a for a in names if a not in order)
        self.order = order

    @classmethod
    def of_folder(cls, dir_, names, safe_ite=None):
        registry, source = read_registry(dir_, safe_ite)
        return cls(names, experiment_list(dir_, "algorithms"), registry, source)

    def label(self, name):
        return self.titles.get(name, name)

    def color(self, name):
        """The registry's algorithms by their place in it; the others after them, in this order."""
        if name in self.registry_order:
            i = self.registry_order.index(name)
        else:
            others = [a for a in self.order if a not in self.registry_order]
            i = len(self.registry_order) + (others.index(name) if name in others else len(others))
        return PALETTE[i % len(PALETTE)]
