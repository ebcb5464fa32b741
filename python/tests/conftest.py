"""Shared fixtures of the safeite tests: a small map built once by the CLI (tiny grid, short
episodes), cached in the build folder under a lock like tests/cli's, and the CLI itself."""

import fcntl
import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

import safeite

SRC = Path(os.environ.get("SAFEITE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SAFEITE_CLI", str(SRC / "build" / "apps" / "safe-ite"))
CACHE = Path(os.environ.get("SAFEITE_TEST_CACHE", SRC / "build" / "tests" / "python"))
SCRIPTS = SRC / "scripts"
sys.path.insert(0, str(SCRIPTS))
import trial_log  # noqa: E402  (scripts/trial_log.py: the trial log reader the scripts use)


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


def cvt_map_config_text(evaluations=100, centroids=30):
    """map_config_text's robot, descriptor and budget in a CVT archive (docs/qd.md)."""
    cvt = f"archive:\n  type: cvt\n  centroids: {centroids}\n  samples: 600\n  dimensions:\n"
    text = map_config_text(evaluations).replace("archive:\n  dimensions:\n", cvt)
    return text.replace(", bins: 3", "").replace(", bins: 4", "")


def run_cli(*args, cwd=None, check=True):
    r = subprocess.run([CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"safe-ite {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


def cached_config(text, name):
    """A map config in the test cache, named by its content and what the map depends on."""
    CACHE.mkdir(parents=True, exist_ok=True)
    key = hashlib.sha1((text + safeite.__version__ + (SRC / "configs/icub_crawler.yaml").read_text() +
                        (SRC / "models/icub_crawler.xml").read_text()).encode()).hexdigest()[:16]
    config = CACHE / f"{name}_{key}.yaml"
    config.write_text(text) if not config.exists() else None
    return config


def cached_map(config):
    """The map of a cached config, built by `safe-ite map build` (once per content, shared by parallel tests)."""
    out = config.with_suffix(".h5")
    with open(CACHE / "map.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not out.exists():
            tmp = CACHE / (out.stem + ".building.h5")
            run_cli("map", "build", "--config", config, "--out", tmp, "--overwrite", "--quiet")
            os.replace(tmp, out)
            for suffix in (".config.yaml", ".stats.jsonl"):
                os.replace(str(tmp).replace(".h5", suffix), str(out).replace(".h5", suffix))
    return out


@pytest.fixture(scope="session")
def small_map_config():
    return cached_config(map_config_text(), "map")


@pytest.fixture(scope="session")
def small_map_path(small_map_config):
    """The small grid map (3^4 x 4 cells), built by `safe-ite map build`."""
    return cached_map(small_map_config)


@pytest.fixture(scope="session")
def small_cvt_map_path():
    """A small CVT map (30 centroids over the same descriptor), built by `safe-ite map build`."""
    return cached_map(cached_config(cvt_map_config_text(), "cvt_map"))


@pytest.fixture(scope="session")
def small_map(small_map_path):
    return safeite.Map.load(str(small_map_path))


@pytest.fixture(scope="session")
def robot():
    return safeite.RobotModel()


def read_log(path):
    """Every line of a trial log, read and checked by scripts/trial_log.py."""
    return trial_log.read(path).records


# CTest reads a suite's exit code (python/tests/CMakeLists.txt): a suite whose tests were all
# skipped exits 77, its SKIP_RETURN_CODE, instead of pytest's 0; one that collected no test keeps
# pytest's 5 (a failure: a CTest test that runs nothing never passes).
SKIPPED_EXIT_CODE = 77


def pytest_sessionfinish(session, exitstatus):
    stats = getattr(session.config.pluginmanager.get_plugin("terminalreporter"), "stats", {})
    ran = any(stats.get(k) for k in ("passed", "failed", "error", "xfailed", "xpassed"))
    if exitstatus == 0 and stats.get("skipped") and not ran:
        session.exitstatus = SKIPPED_EXIT_CODE
    elif exitstatus == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("\nno test collected: this suite fails (a filter or a file name is wrong)")
