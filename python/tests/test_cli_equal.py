"""The module gives the CLI's results for the same inputs and seeds: map build, eval, and one
adaptation run trial by trial, with the same durable trial log."""

import json

import numpy as np

import safeite
from conftest import read_log, run_cli


def test_build_map_equals_cli(small_map_config, small_map, tmp_path):
    out = tmp_path / "py.h5"
    seen = []
    summary = safeite.build_map(str(small_map_config), str(out), threads=2, progress=seen.append)
    assert not summary["interrupted"] and summary["evaluations"] == 300
    assert seen and seen[-1]["evaluations"] == 300 and seen[0]["evaluations"] == 100
    m = safeite.Map.load(str(out))
    for a in ("descriptors", "objectives", "measures", "solutions", "cells"):
        np.testing.assert_array_equal(getattr(m, a), getattr(small_map, a))
    assert m.threshold == small_map.threshold
    assert (tmp_path / "py.config.yaml").read_text() == \
        small_map_config.with_suffix(".config.yaml").read_text()


def test_build_map_with_physics_overrides_equals_cli(small_map, tmp_path):
    """A map config's physics: block passes through build_map: the same map as the CLI's, built with
    the overrides (recorded) and still the robot file's (its hash)."""
    from conftest import map_config_text
    config = tmp_path / "pgs.yaml"
    config.write_text(map_config_text(100) + "physics: {solver: pgs, iterations: 10}\n")
    safeite.build_map(str(config), str(tmp_path / "py.h5"), threads=2)
    run_cli("map", "build", "--config", config, "--out", tmp_path / "cli.h5", "--quiet")
    py, cli = safeite.Map.load(str(tmp_path / "py.h5")), safeite.Map.load(str(tmp_path / "cli.h5"))
    for a in ("descriptors", "objectives", "measures", "solutions", "cells"):
        np.testing.assert_array_equal(getattr(py, a), getattr(cli, a))
    assert py.metadata["physics"] == '{"iterations":10,"solver":"pgs"}'
    assert "physics: {iterations: 10, solver: pgs}" in py.metadata["config_yaml"]
    assert py.metadata["robot_model_hash"] == small_map.metadata["robot_model_hash"]


def test_evaluate_equals_cli(robot):
    params = np.linspace(0.1, 0.9, robot.num_params)
    text = ",".join(repr(float(v)) for v in params)
    r = run_cli("eval", "--params", text, "--damage", "locked_hip", "--seed", 7, "--noise", "--duration", 1.5, "--json")
    cli = json.loads(r.stdout)
    cli = cli[0] if isinstance(cli, list) else cli
    cli = cli.get("result", cli)
    py = robot.evaluate(params, damage="locked_hip", seed=7, noise=True, duration=1.5).to_dict()
    for key in ("speed", "safety", "contacts", "valid", "steps", "peak_force", "mean_torque"):
        assert py[key] == cli[key], key


def strip(line):
    line = dict(line)
    line.pop("wall_time", None)
    line.pop("start_time", None)
    line.pop("wall_time_s", None)  # the run's duration, in the CLI's summary line
    return line


def test_adaptation_equals_cli_trial_by_trial(small_map_path, small_map, tmp_path):
    cli_log = tmp_path / "cli.jsonl"
    run_cli("adapt", "--map", small_map_path, "--algo", "site", "--damage", "locked_hip", "--seed", 5,
            "--trials", 6, "--log", cli_log, "--quiet")
    sim = safeite.SimulatedRobot(small_map, "locked_hip", seed=5)
    # the CLI's sim default: 5 noisy and 1 noise-free re-run of the best safe trial's gait
    ad = safeite.Adapter(small_map, algorithm="site", trials=6, seed=5,
                         revalidation={"noisy": 5, "noise_free": 1})
    py_log = tmp_path / "py.jsonl"
    ad.log_to(str(py_log), robot=sim.info, robot_name=sim.name)
    while not ad.done:
        ad.tell(**sim(ad.ask()))
    reruns = ad.revalidate(sim)
    cli_lines, py_lines = read_log(cli_log), read_log(py_log)
    n = 8 + (6 if ad.best_safe is not None else 0)  # header, 6 trials, summary, re-runs
    assert len(cli_lines) == len(py_lines) == n
    for c, p in zip(cli_lines, py_lines):
        assert strip(c) == strip(p)
    # both summaries give the run's duration, under the same key
    assert cli_lines[7]["wall_time_s"] > 0 and py_lines[7]["wall_time_s"] > 0
    assert [strip(r.to_dict()) for r in ad.trials] == [strip(x) for x in cli_lines[1:7]]
    assert [strip(r) for r in reruns] == [strip(x) for x in cli_lines[8:]]
    assert ad.revalidation["plan"] == {"noisy": 5, "noise_free": 1}
    assert ad.revalidation["noisy_reruns"] == (5 if ad.best_safe is not None else 0)


def test_resume_continues_the_same_run(small_map, tmp_path):
    def fake_robot(p):
        return {"speed": float(p.params[:5].mean()), "safety": [float(1.0 + p.params[5])]}

    full = safeite.Adapter(small_map, algorithm="site", trials=5)
    safeite.run(full, fake_robot)
    log = tmp_path / "log.jsonl"
    first = safeite.Adapter(small_map, algorithm="site", trials=5)
    first.log_to(str(log))
    safeite.run(first, fake_robot, max_trials=2)
    first.close()
    again = safeite.Adapter(small_map, algorithm="site", trials=5)
    assert again.resume(str(log)) == 2
    safeite.run(again, fake_robot)
    assert [r.cell for r in again.trials] == [r.cell for r in full.trials]
    lines = read_log(log)
    assert [x["type"] for x in lines] == ["header"] + ["trial"] * 5 + ["summary"]
    # A finished log is refused, as by the CLI.
    with __import__("pytest").raises(safeite.StateError):
        safeite.Adapter(small_map, algorithm="site", trials=5).resume(str(log))


def test_evaluate_with_a_gap_equals_cli(robot):
    r = run_cli("eval", "--reference", "--damage", "locked_hip", "--gap", "gap-hard", "--seed", 3, "--noise",
                "--duration", 1.5, "--json")
    cli = json.loads(r.stdout)
    py = robot.evaluate(robot.reference, damage="locked_hip", gap="gap-hard", seed=3, noise=True,
                        duration=1.5).to_dict()
    for key in ("speed", "safety", "contacts", "valid", "steps"):
        assert py[key] == cli[key], key
    assert cli["gap"] == robot.gap_profile("gap-hard", seed=3)
    batch = robot.evaluate_batch(np.array([robot.reference]), damage="locked_hip", gap="gap-hard", seed=3,
                                 noise=True, duration=1.5)
    assert batch[0].speed == py["speed"]


def test_adaptation_with_a_gap_equals_cli_trial_by_trial(small_map_path, small_map, tmp_path):
    cli_log = tmp_path / "cli.jsonl"
    run_cli("adapt", "--map", small_map_path, "--algo", "site", "--damage", "locked_hip", "--gap", "gap-medium",
            "--seed", 5, "--trials", 4, "--log", cli_log, "--quiet")
    sim = safeite.SimulatedRobot(small_map, "locked_hip", seed=5, gap="gap-medium")
    assert sim.info["gap"]["name"] == "gap-medium"
    ad = safeite.Adapter(small_map, algorithm="site", trials=4, seed=5,
                         revalidation={"noisy": 5, "noise_free": 1})
    py_log = tmp_path / "py.jsonl"
    ad.log_to(str(py_log), robot=sim.info, robot_name=sim.name)
    while not ad.done:
        ad.tell(**sim(ad.ask()))
    ad.revalidate(sim)
    cli_lines, py_lines = read_log(cli_log), read_log(py_log)
    assert cli_lines[0]["config"]["robot"]["gap"] == py_lines[0]["config"]["robot"]["gap"]
    assert len(cli_lines) == len(py_lines)
    for c, p in zip(cli_lines, py_lines):
        assert strip(c) == strip(p)
