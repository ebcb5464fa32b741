#!/usr/bin/python3
"""The benchmark's frozen defaults (docs/benchmark.md, rule 2) against the code's.

docs/benchmark.md names the defaults fingerprint frozen for the held-out run; `safe-ite algorithms --json
--fingerprint-of ALGORITHMS` gives the code's for the algorithms of the held-out run. They must agree,
so that a change of any algorithm's defaults is a conscious decision (a new held-out run, on new seeds
if made after looking at its results). The committed held-out results (results/benchmark*/summary.json),
once there, must have run with them.

Usage: test_frozen_defaults.py SAFE_ITE SOURCE_DIR"""
import json
import os
import re
import subprocess
import sys

binary, source = sys.argv[1], sys.argv[2]
# The frozen set is the held-out run's algorithms (every algorithm registered when it was frozen); one
# added since has defaults of its own and changes no fingerprint of theirs.
frozen_set = []
held_out = os.path.join(source, "results", "benchmark", "summary.json")
if os.path.exists(held_out):
    with open(held_out) as f:
        frozen_set = json.load(f)["algorithms"]
command = [binary, "algorithms", "--json"] + (["--fingerprint-of", ",".join(frozen_set)] if frozen_set else [])
code = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)["defaults_fingerprint"]
with open(os.path.join(source, "docs", "benchmark.md")) as f:
    m = re.search(r"Frozen defaults fingerprint: `([0-9a-f]{16})`", f.read())
failures = []
if not m:
    failures.append("docs/benchmark.md names no frozen defaults fingerprint (\"Frozen defaults fingerprint: `...`\")")
elif m.group(1) != code:
    failures.append(f"docs/benchmark.md froze the defaults at {m.group(1)}, the code has {code}: the defaults "
                    "changed after the freeze; rerun the held-out benchmark (on new seeds if the change was made "
                    "after looking at its results) and update docs/benchmark.md")
for name in ("benchmark", "benchmark-moite-20bw"):
    path = os.path.join(source, "results", name, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            ran = json.load(f).get("defaults_fingerprint")
        if ran != code:
            failures.append(f"{path} ran with defaults {ran}, the code has {code}: rerun the held-out benchmark")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"test_frozen_defaults: the code's defaults are the frozen ones ({code})")
