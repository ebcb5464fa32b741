"""The bad-input catalogue in Python: wrong shapes, NaN, wrong types and absurd values raise a
Python exception (a safeite.Error subclass that is also ValueError/OSError, or TypeError) naming
the argument, never a crash; file errors carry the CLI's messages."""

import math

import numpy as np
import pytest

import safeite
from safeite import gp
from conftest import run_cli

NAN = float("nan")


def cli_error(*args):
    r = run_cli(*args, check=False)
    assert r.returncode != 0
    return r.stderr.strip().removeprefix("safe-ite: error: ")


def test_map_files_same_messages_as_cli(tmp_path):
    missing = tmp_path / "missing.h5"
    with pytest.raises(safeite.IoError) as e:
        safeite.Map.load(str(missing))
    assert isinstance(e.value, OSError) and isinstance(e.value, safeite.Error)
    corrupt = tmp_path / "corrupt.h5"
    corrupt.write_bytes(b"not an HDF5 file" * 10)
    with pytest.raises(safeite.IoError) as e:
        safeite.Map.load(str(corrupt))
    assert str(e.value) == cli_error("adapt", "--map", corrupt, "--damage", "intact", "--log", tmp_path / "l.jsonl")


def test_robot_files_same_messages_as_cli(tmp_path):
    bad = tmp_path / "robot.yaml"
    bad.write_text("name: x\nmodel: nowhere.xml\n")
    with pytest.raises(safeite.Error) as e:
        safeite.RobotModel(str(bad))
    assert str(e.value) == cli_error("eval", "--robot", bad, "--reference")
    with pytest.raises(ValueError) as e:
        safeite.RobotModel("no_such_builtin")
    assert "no_such_builtin" in str(e.value)


@pytest.mark.parametrize("body, words", [
    ("mass: {scale: -1}\n", "mass.scale: expected [0.1, 10], got -1"),
    ("latency: {steps: 1000}\n", "latency.steps: expected 0..100, got 1000"),
    ("mass: {scale: 1.1, bodies: [tail]}\n", "mass: unknown body 'tail' in the robot model"),
    ("friction: {scael: 1}\n", "scael"),
])
def test_gap_profiles_same_messages_as_cli(robot, tmp_path, body, words):
    bad = tmp_path / "g.yaml"
    bad.write_text("name: g\n" + body)
    for call in (lambda: robot.evaluate(robot.reference, gap=str(bad)), lambda: robot.gap_profile(str(bad))):
        with pytest.raises(safeite.ConfigError) as e:
            call()
        assert words in str(e.value)
        assert str(e.value) == cli_error("eval", "--reference", "--gap", bad)
    with pytest.raises(safeite.ConfigError, match="unknown gap profile 'gap-none-such'"):
        robot.evaluate(robot.reference, gap="gap-none-such")


@pytest.mark.parametrize("params, exc, words", [
    ([0.5] * 3, ValueError, "37"),
    ([[0.5] * 37], ValueError, "1-D"),
    ([0.5] * 36 + [NAN], ValueError, "not finite"),
    ([0.5] * 36 + [2.0], ValueError, ""),
    ("abc", TypeError, "params"),
    (None, TypeError, "params"),
    ([object()] * 37, TypeError, "params"),
])
def test_evaluate_bad_params(robot, params, exc, words):
    with pytest.raises(exc) as e:
        robot.evaluate(params)
    assert words in str(e.value)


def test_evaluate_bad_options(robot):
    p = robot.reference
    with pytest.raises(ValueError, match="no_such_damage"):
        robot.evaluate(p, damage="no_such_damage")
    with pytest.raises(ValueError, match="duration"):
        robot.evaluate(p, duration=-1.0)
    with pytest.raises(ValueError, match="duration"):
        robot.evaluate(p, duration=NAN)
    with pytest.raises(TypeError):
        robot.evaluate(p, seed=-1)
    with pytest.raises(ValueError, match="2-D"):
        robot.evaluate_batch(p)
    with pytest.raises(ValueError, match="columns"):
        robot.evaluate_batch(np.zeros((2, 5)))
    with pytest.raises(ValueError, match="threads"):
        robot.evaluate_batch(np.stack([p]), threads=-2)
    assert robot.evaluate_batch(np.zeros((0, 37))) == []


def test_map_bad_calls(small_map):
    with pytest.raises(ValueError, match="5 values"):
        small_map.cell_of([0.5, 0.5])
    with pytest.raises(ValueError, match="not finite"):
        small_map.cell_of([0.5, 0.5, NAN, 0.5, 1.0])
    with pytest.raises(TypeError):
        small_map.cell_of("abcde")
    with pytest.raises(safeite.IoError):
        small_map.save("/nonexistent/folder/map.h5")


def test_adapter_bad_construction(small_map):
    with pytest.raises(ValueError, match="algorithm"):
        safeite.Adapter(small_map, algorithm="nope")
    with pytest.raises(safeite.ConfigError, match="no_such_key"):
        safeite.Adapter(small_map, config={"no_such_key": 1})
    with pytest.raises(ValueError, match="length_scale"):
        safeite.Adapter(small_map, config={"length_scale": -1.0})
    with pytest.raises(ValueError):
        safeite.Adapter(small_map, config={"length_scale": NAN})
    with pytest.raises(TypeError):
        safeite.Adapter(small_map, config={"kernel": object()})
    with pytest.raises(TypeError):
        safeite.Adapter(small_map, config=[1, 2])
    with pytest.raises(ValueError, match="trials"):
        safeite.Adapter(small_map, trials=0)
    with pytest.raises(ValueError, match="no_measure"):
        safeite.Adapter(small_map, safety_measures=["no_measure"])
    with pytest.raises(TypeError):
        safeite.Adapter("map.h5")


def test_adapter_bad_tell(small_map):
    ad = safeite.Adapter(small_map, trials=3)
    with pytest.raises(safeite.StateError):
        ad.tell(speed=0.1, safety=[1.0])
    ad.ask()
    for kwargs, exc in [({"speed": NAN, "safety": [1.0]}, ValueError),
                        ({"speed": 0.1, "safety": [1.0, 2.0]}, ValueError),
                        ({"speed": 0.1, "safety": [math.inf]}, ValueError),
                        ({"speed": "fast", "safety": [1.0]}, TypeError),
                        ({"speed": 0.1}, ValueError),
                        ({"safety": [1.0]}, ValueError),
                        ({"speed": 0.1, "safety": [1.0], "wall_time": -1.0}, ValueError)]:
        with pytest.raises(exc):
            ad.tell(**kwargs)
    # Nothing changed: the pending trial can still be told.
    assert ad.tell(speed=0.1, safety=1.0).trial == 1


def test_adapter_logs(small_map, tmp_path):
    ad = safeite.Adapter(small_map, trials=3)
    log = tmp_path / "log.jsonl"
    ad.log_to(str(log))
    with pytest.raises(safeite.StateError):
        ad.log_to(str(tmp_path / "other.jsonl"))
    other = safeite.Adapter(small_map, trials=3)
    with pytest.raises(safeite.IoError, match="already exists"):
        other.log_to(str(log))
    with pytest.raises(safeite.IoError):
        other.resume(str(tmp_path / "missing.jsonl"))
    changed = safeite.Adapter(small_map, trials=4)
    with pytest.raises(safeite.IoError):
        changed.resume(str(log))  # in use (locked), and its config differs
    with pytest.raises(TypeError):
        safeite.Adapter(small_map).log_to(str(tmp_path / "x.jsonl"), robot={"k": object()})


def test_build_map_bad_calls(small_map_config, tmp_path):
    with pytest.raises(ValueError, match="unknown gap profile 'gap-extreme'"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), gap="gap-extreme")
    assert not (tmp_path / "m.h5").exists()
    with pytest.raises(ValueError, match="resume and overwrite"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), resume=True, overwrite=True)
    with pytest.raises(ValueError, match="threads"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), threads=-1)
    with pytest.raises(ValueError, match="evals"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), evals=0)
    with pytest.raises(ValueError, match=r"evals: expected 1\.\.1000000000, got 1000000000000"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), evals=10**12)
    with pytest.raises(ValueError, match=r"threads: expected 0\.\.1024, got 99999"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), threads=99999)
    with pytest.raises(TypeError, match="progress"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), progress=3)
    with pytest.raises(safeite.IoError, match="--resume needs"):
        safeite.build_map(str(small_map_config), str(tmp_path / "m.h5"), resume=True)
    with pytest.raises(safeite.Error):
        safeite.build_map(str(tmp_path / "missing.yaml"), str(tmp_path / "m.h5"))


def test_gp_bad_calls():
    x = np.random.default_rng(0).random((5, 2))
    with pytest.raises(ValueError, match="prior_mean"):
        gp.CandidateGP(x, np.zeros(4))
    with pytest.raises(ValueError, match="not finite"):
        gp.CandidateGP(np.full((5, 2), NAN), np.zeros(5))
    with pytest.raises(ValueError):
        gp.CandidateGP(x, np.zeros(5), kernel="cubic")
    with pytest.raises(ValueError):
        gp.CandidateGP(x, np.zeros(5), length_scale=0.0)
    g = gp.CandidateGP(x, np.zeros(5))
    with pytest.raises(ValueError, match="index"):
        g.add(5, 1.0)
    with pytest.raises(ValueError, match="y"):
        g.add(0, NAN)
    with pytest.raises(safeite.StateError):
        g.remove_last()
    with pytest.raises(ValueError, match="columns"):
        g.predict(np.zeros((2, 3)), np.zeros(2))
    with pytest.raises(ValueError, match="variance"):
        gp.Posterior([0.0], [-1.0])
    with pytest.raises(ValueError):
        gp.upper_confidence_bound(gp.Posterior([0.0], [1.0]), -1.0)
    with pytest.raises(ValueError, match="constraints"):
        gp.constrained_expected_improvement(gp.Posterior([0.0], [1.0]), [gp.Posterior([0.0, 1.0], [1.0, 1.0])])
    with pytest.raises(ValueError):
        gp.argmax([0.1, NAN])
    with pytest.raises(ValueError):
        gp.argmax([0.1, 0.2], excluded=[True, True])
    with pytest.raises(ValueError, match="excluded"):
        gp.argmax([0.1, 0.2], excluded=[True])


def test_map_from_arrays_bad_calls():
    x, f, d, m = np.random.rand(10, 3), np.random.rand(10), np.random.rand(10, 1), np.random.rand(10, 1)
    good = [{"name": "a", "bins": 4, "lower": 0.0, "upper": 1.0}]
    for grid, exc, words in [([{"name": "a"}], ValueError, "missing key 'bins'"),
                             ([dict(good[0], bins="x")], TypeError, "bins"),
                             ([dict(good[0], bins=0)], ValueError, "bins"),
                             ([dict(good[0], lower=NAN)], ValueError, "lower"),
                             ([3], TypeError, "grid[0]")]:
        with pytest.raises(exc, match=words.replace("[", r"\[").replace("]", r"\]")):
            safeite.Map.from_arrays(grid, x, f, d, m, ["safety"])
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        safeite.Map.from_arrays(good, x * 3, f, d, m, ["safety"])
    with pytest.raises(ValueError, match="one row per solution"):
        safeite.Map.from_arrays(good, x, f, d[:5], m, ["safety"])
    unsaved = safeite.Map.from_arrays(good, x, f, d, m, ["safety"], threshold=0.5)
    with pytest.raises(ValueError, match="map_hash"):  # save() and load() it first
        safeite.Adapter(unsaved).log_to("/tmp/never-written.jsonl")
