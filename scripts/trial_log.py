"""The trial log of `safe-ite adapt` (JSON lines), read as the C++ reader reads it.

One module for every Python reader (scripts/hexapod_md.py, scripts/prior_diagnostics.py,
scripts/map_weights.py, the safeite module's tests): the standard library only, so that it runs
with any python3 and without the compiled module. Installed with the scripts
(share/safe-ite/scripts); a script next to it imports it after
`sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))`.

The format (src/ite/include/safeite/ite/trial_log.hpp, docs/robot-bridge.md): a header line
{"type": "header", "format": "safe-ite-trial-log", "version": 1, ...}, one line per trial
{"type": "trial", "trial": 1, 2, ..., ...}, the summary line once the trials are over, then one
line per re-run of the recommended gait {"type": "revalidation", "rerun": 1, 2, ..., "noise",
"trial", "cell", "ok", "speed", "safety", "safe", ...} (re-validation; none in older logs). A crash
can only cut the last line: a last line without its newline is ignored (TrialLog.truncated_last_line
says so). Anything else that does not parse is corruption: TrialLogError "PATH: line N: PROBLEM".

    import trial_log
    log = trial_log.read("runs/site.jsonl")
    log.header["algorithm"], [t["speed"] for t in log.trials if t["ok"]], log.summary, log.revalidation
"""
import json
from typing import Any, Dict, List, NamedTuple, Optional

FORMAT = "safe-ite-trial-log"
VERSIONS = (1,)


class TrialLogError(ValueError):
    """A log that is not a complete or cut safe-ite trial log; the message names the file and line."""


class TrialLog(NamedTuple):
    path: str
    header: Dict[str, Any]
    trials: List[Dict[str, Any]]      # trial numbers 1, 2, ... in order
    summary: Optional[Dict[str, Any]]  # the summary line (with its "type"), if the run finished
    truncated_last_line: bool          # a partial last line (no newline) was ignored
    revalidation: List[Dict[str, Any]] = []  # the re-runs after the summary, re-run numbers 1, 2, ...

    @property
    def records(self) -> List[Dict[str, Any]]:
        """Every line in file order: the header, the trials, the summary if there is one, its re-runs."""
        return ([self.header] + self.trials + ([self.summary] if self.summary is not None else [])
                + self.revalidation)


def _parse(path: str, number: int, text: str) -> Dict[str, Any]:
    try:
        record = json.loads(text)
    except ValueError as e:
        raise TrialLogError(f"{path}: line {number}: not JSON ({e})") from None
    if not isinstance(record, dict):
        raise TrialLogError(f"{path}: line {number}: expected a JSON object")
    return record


def _check_header(path: str, record: Dict[str, Any]) -> None:
    if record.get("type") != "header":
        raise TrialLogError(f"{path}: line 1: expected the header line (type 'header'), got type "
                            f"{record.get('type')!r}")
    if record.get("format") != FORMAT:
        raise TrialLogError(f"{path}: line 1: not a safe-ite trial log (format {record.get('format')!r})")
    if record.get("version") not in VERSIONS:
        raise TrialLogError(f"{path}: line 1: unsupported trial log version {record.get('version')!r} "
                            f"(this reads {', '.join(map(str, VERSIONS))})")


def _check_rerun(path: str, number: int, record: Dict[str, Any], header: Dict[str, Any],
                 trials: List[Dict[str, Any]], reruns: List[Dict[str, Any]]) -> None:
    """A re-run after the summary: numbered from 1, of one safe trial of the log, within the
    header's plan when it has one (logs from before re-validation do not)."""
    where = f"{path}: line {number}: "
    if record.get("rerun") != len(reruns) + 1:
        raise TrialLogError(f"{where}re-run {record.get('rerun')!r}, expected {len(reruns) + 1}")
    trial = record.get("trial")
    if (not isinstance(trial, int) or not 1 <= trial <= len(trials) or not trials[trial - 1].get("safe")
            or trials[trial - 1].get("cell") != record.get("cell")):
        raise TrialLogError(f"{where}re-run of trial {trial!r}, cell {record.get('cell')!r}, which is not a "
                            f"safe trial of this log")
    if reruns and reruns[0].get("trial") != trial:
        raise TrialLogError(f"{where}re-run of trial {trial}, re-run 1 of trial {reruns[0].get('trial')} "
                            f"(a run re-runs one gait)")
    plan = header.get("revalidation")
    if isinstance(plan, dict):
        if record["rerun"] > plan.get("noisy", 0) + plan.get("noise_free", 0):
            raise TrialLogError(f"{where}re-run {record['rerun']} beyond the header's plan {plan}")
        if record.get("noise") != (record["rerun"] <= plan.get("noisy", 0)):
            raise TrialLogError(f"{where}re-run {record['rerun']}: noise {record.get('noise')!r} does not "
                                f"follow the header's plan {plan} (the noisy re-runs first)")


def read(path) -> TrialLog:
    """Reads and checks a whole log: the header first, trial numbers consecutive from 1, nothing
    after a summary but its re-runs. Raises TrialLogError for anything but a cut last line, OSError
    for a missing file."""
    path = str(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    truncated = lines[-1] != ""  # the last line lacks its newline: cut by a crash
    if truncated:
        lines.pop()
    else:
        lines.pop()  # the empty string after the last newline
    header, trials, summary, reruns = None, [], None, []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            raise TrialLogError(f"{path}: line {number}: empty line")
        record = _parse(path, number, line)
        if header is None:
            _check_header(path, record)
            header = record
        elif record.get("type") == "revalidation":
            if summary is None:
                raise TrialLogError(f"{path}: line {number}: a re-run before the summary")
            _check_rerun(path, number, record, header, trials, reruns)
            reruns.append(record)
        elif summary is not None:
            raise TrialLogError(f"{path}: line {number}: a line after the summary (only re-runs follow it)")
        elif record.get("type") == "trial":
            if record.get("trial") != len(trials) + 1:
                raise TrialLogError(f"{path}: line {number}: trial {record.get('trial')!r}, expected "
                                    f"{len(trials) + 1}")
            trials.append(record)
        elif record.get("type") == "summary":
            summary = record
        else:
            raise TrialLogError(f"{path}: line {number}: unknown line type {record.get('type')!r}")
    if header is None:
        raise TrialLogError(f"{path}: not a trial log: it has no complete header line")
    return TrialLog(path, header, trials, summary, truncated, reruns)
