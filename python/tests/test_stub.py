"""The type stub matches the module (mypy's stubtest: every public name in both, with the
allowlist of what pybind11 classes cannot state), and the examples type-check against it."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import SRC

HERE = Path(__file__).resolve().parent


def have_mypy():
    return subprocess.run([sys.executable, "-c", "import mypy"], capture_output=True).returncode == 0


pytestmark = pytest.mark.skipif(not have_mypy(), reason="mypy is not installed (apt-get install mypy)")


def test_stubtest():
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "safeite", "--allowlist",
                        str(HERE / "stubtest_allowlist.txt")], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_on_examples(tmp_path):
    examples = sorted(str(p) for p in (SRC / "examples" / "python").glob("*.py"))
    assert len(examples) >= 2
    r = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path),
                        "--ignore-missing-imports", *examples], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stdout + r.stderr


def test_examples_run(small_map_path, tmp_path):
    ex = SRC / "examples" / "python"
    r = subprocess.run([sys.executable, str(ex / "adapt_with_my_robot.py"), "--map", str(small_map_path),
                        "--trials", "3", "--log", str(tmp_path / "log.jsonl")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "best safe trial" in r.stdout and (tmp_path / "log.jsonl").exists()
    r = subprocess.run([sys.executable, str(ex / "inspect_map.py"), "--map", str(small_map_path),
                        "--out", str(tmp_path / "map.png")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "map.png").stat().st_size > 1000
