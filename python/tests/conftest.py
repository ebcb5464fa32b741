"""Shared fixtures of the safeite tests: a small map built once by the CLI (tiny grid, short
episodes), cached in the build folder under a lock like tests/cli's, and the CLI itself."""

import fcntl
import hashlib
import json
import os
import subprocess
from pathlib import Path

import pytest

import safeite

SRC = Path(os.environ.get("SAFEITE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SAFEITE_CLI", str(SRC / "build" / "apps" / "safe-ite"))
CACHE = Path(os.environ.get("SAFEITE_TEST_CACHE", SRC / "build" / "tests" / "python"))


def map_config_text(evaluations=300):
    return (
        f"robot: {SRC}/configs/icub_crawler.yaml\n"
        f"seed: 3\nevaluations: {evaluations}\ncheckpoint_every: 100\nthreads: 2\nepisode_duration: 1.5\n"
        "archive:\n  dimensions:\n"
        "    - {name: left_arm, bins: 3, lower: 0, upper: 1}\n    - {name: right_arm, bins: 3, lower: 0, upper: 1}\n"
        "    - {name: left_leg, bins: 3, lower: 0, upper: 1}\n    - {name: right_leg, bins: 3, lower: 0, upper: 1}\n"
        "    - {name: safety, bins: 4, lower: 1.0, upper: 2.2}\n"
        "  measures: [speed, safety, peak_force]\n"
        "map_elites: {initial_batch: 100, batch_size: 50}\n")


def run_cli(*args, cwd=None, check=True):
    r = subprocess.run([CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"safe-ite {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


@pytest.fixture(scope="session")
def small_map_config():
    CACHE.mkdir(parents=True, exist_ok=True)
    text = map_config_text()
    key = hashlib.sha1((text + safeite.__version__ + (SRC / "configs/icub_crawler.yaml").read_text() +
                        (SRC / "models/icub_crawler.xml").read_text()).encode()).hexdigest()[:16]
    config = CACHE / f"map_{key}.yaml"
    config.write_text(text) if not config.exists() else None
    return config


@pytest.fixture(scope="session")
def small_map_path(small_map_config):
    """The small map, built by `safe-ite map build` (once per content, shared by parallel tests)."""
    out = small_map_config.with_suffix(".h5")
    with open(CACHE / "map.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not out.exists():
            tmp = CACHE / (out.stem + ".building.h5")
            run_cli("map", "build", "--config", small_map_config, "--out", tmp, "--overwrite", "--quiet")
            os.replace(tmp, out)
            for suffix in (".config.yaml", ".stats.jsonl"):
                os.replace(str(tmp).replace(".h5", suffix), str(out).replace(".h5", suffix))
    return out


@pytest.fixture(scope="session")
def small_map(small_map_path):
    return safeite.Map.load(str(small_map_path))


@pytest.fixture(scope="session")
def robot():
    return safeite.Robot()


def read_jsonl(path):
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]
