"""scripts/trial_log.py, the trial log reader of the scripts, on logs written by `safe-ite adapt` and
by safeite.Adapter, and on the faults the C++ reader (src/ite/trial_log.cpp) refuses or forgives."""
import json

import pytest

import safeite
from conftest import SRC, run_cli, trial_log


@pytest.fixture(scope="module")
def cli_log(small_map_path, tmp_path_factory):
    log = tmp_path_factory.mktemp("trial_log") / "site.jsonl"
    run_cli("adapt", "--map", small_map_path, "--algo", "site", "--damage", "locked_hip", "--seed", 2,
            "--trials", 4, "--log", log, "--quiet", "--no-revalidate")
    return log


@pytest.fixture(scope="module")
def revalidated_log(small_map_path, tmp_path_factory):
    """A CLI log with re-validation (sim mode's default: 5 noisy and 1 noise-free re-run)."""
    log = tmp_path_factory.mktemp("trial_log") / "site_reval.jsonl"
    run_cli("adapt", "--map", small_map_path, "--algo", "site", "--damage", "locked_hip", "--seed", 2,
            "--trials", 4, "--log", log, "--quiet")
    return log


def test_reads_the_cli_log(cli_log, small_map_path):
    log = trial_log.read(cli_log)
    assert log.header["format"] == "safe-ite-trial-log" and log.header["algorithm"] == "site"
    assert [t["trial"] for t in log.trials] == [1, 2, 3, 4] and not log.truncated_last_line
    assert log.summary is not None and log.summary["type"] == "summary"
    assert [r["type"] for r in log.records] == ["header"] + ["trial"] * 4 + ["summary"]
    assert all(isinstance(t["cell"], int) and "speed" in t and "safe" in t for t in log.trials)
    assert log.records == [json.loads(line) for line in cli_log.read_text().splitlines()]


def test_reads_the_golden_log_of_the_cpp_tests():
    log = trial_log.read(SRC / "tests/data/ite/trial_log_v1.jsonl")
    assert log.header["seed"] == 42 and [t["trial"] for t in log.trials] == [1, 2, 3]
    assert log.summary is not None and not log.truncated_last_line


def test_reads_a_log_of_the_python_adapter(small_map, tmp_path):
    ad = safeite.Adapter(small_map, algorithm="ite", trials=3)
    ad.log_to(str(tmp_path / "py.jsonl"))
    safeite.run(ad, lambda p: {"speed": 0.1, "safety": [1.0]}, max_trials=2)
    ad.close()
    log = trial_log.read(tmp_path / "py.jsonl")
    assert len(log.trials) == 2 and log.summary is None  # an unfinished run
    assert [t["cell"] for t in log.trials] == [r.cell for r in ad.trials]


def test_a_cut_last_line_is_ignored(cli_log, tmp_path):
    text = cli_log.read_text()
    cut = tmp_path / "cut.jsonl"
    lines = text.splitlines(keepends=True)
    cut.write_text("".join(lines[:3]) + lines[3][:20])  # a crash in the middle of trial 3
    log = trial_log.read(cut)
    assert log.truncated_last_line and [t["trial"] for t in log.trials] == [1, 2] and log.summary is None


@pytest.mark.parametrize("change, message", [
    (lambda lines: lines[:2] + ["{not json\n"] + lines[3:], "line 3: not JSON"),
    (lambda lines: lines[:2] + lines[3:], "line 3: trial 3, expected 2"),
    (lambda lines: lines + [lines[1]], "line 7: a line after the summary"),
    (lambda lines: lines[1:], "line 1: expected the header line"),
    (lambda lines: [lines[0].replace("safe-ite-trial-log", "other")] + lines[1:], "not a safe-ite trial log"),
    (lambda lines: lines[:2] + ["\n"] + lines[2:], "line 3: empty line"),
    (lambda lines: lines[:2] + ['{"type": "note"}\n'] + lines[2:], "line 3: unknown line type 'note'"),
    (lambda lines: [], "no complete header line"),
])
def test_corruption_names_the_file_and_line(cli_log, tmp_path, change, message):
    bad = tmp_path / "bad.jsonl"
    bad.write_text("".join(change(cli_log.read_text().splitlines(keepends=True))))
    with pytest.raises(trial_log.TrialLogError, match=message) as e:
        trial_log.read(bad)
    assert str(e.value).startswith(str(bad))


def test_reads_the_reruns_after_the_summary(revalidated_log):
    log = trial_log.read(revalidated_log)
    assert log.header["revalidation"] == {"noisy": 5, "noise_free": 1}
    assert log.summary is not None
    best = log.summary["best_safe"]
    if best is None:
        assert log.revalidation == []
        return
    assert [r["rerun"] for r in log.revalidation] == [1, 2, 3, 4, 5, 6]
    assert [r["noise"] for r in log.revalidation] == [True] * 5 + [False]
    assert {r["trial"] for r in log.revalidation} == {best["trial"]}
    assert log.records == [json.loads(line) for line in revalidated_log.read_text().splitlines()]


def test_reads_the_golden_revalidation_log_of_the_cpp_tests():
    log = trial_log.read(SRC / "tests/data/ite/trial_log_v1_revalidation.jsonl")
    assert [r["rerun"] for r in log.revalidation] == [1, 2, 3] and log.revalidation[2]["noise"] is False
    assert trial_log.read(SRC / "tests/data/ite/trial_log_v1.jsonl").revalidation == []


@pytest.mark.parametrize("change, message", [  # header, 4 trials, summary, 6 re-runs
    (lambda lines: lines[:5] + [lines[6]] + lines[5:], "line 6: a re-run before the summary"),
    (lambda lines: lines[:6] + lines[7:], "line 7: re-run 2, expected 1"),
    (lambda lines: lines + [lines[1]], "line 13: a line after the summary"),
    (lambda lines: lines[:6] + [lines[6].replace('"trial":', '"trial": 99, "x":')] + lines[7:],
     "not a safe trial of this log"),
    (lambda lines: lines[:11] + [lines[11].replace('"noise":false', '"noise":true')],
     "does not follow the header's plan"),
])
def test_rerun_corruption_names_the_line(revalidated_log, tmp_path, change, message):
    lines = revalidated_log.read_text().splitlines(keepends=True)
    if len(lines) < 12:
        pytest.skip("no safe trial in this run: no re-runs")
    bad = tmp_path / "bad.jsonl"
    bad.write_text("".join(change(lines)))
    with pytest.raises(trial_log.TrialLogError, match=message):
        trial_log.read(bad)


def test_a_missing_log_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        trial_log.read(tmp_path / "none.jsonl")
