"""The experiment folder of `safe-ite experiment` (docs/experiment.md, "The output folder"), for the scripts.

The Python twin of safeite::ExperimentLayout (src/core/include/safeite/core/experiment_layout.hpp),
with the same names, so that the folder is spelled once per language:

  DIR/experiment.yaml                               the resolved config
  DIR/maps/map<k>.h5                                the maps, unless maps.paths names them
  DIR/logs/<condition>/<algorithm>/map<k>_rep<r>.jsonl every run's trial log; the condition is the
                                                    damage, or "<damage>+<gap>" in an experiment with gaps
  DIR/runs.csv, DIR/curves.csv, DIR/timing.json, DIR/summary.json, DIR/summary.md, DIR/videos/,
  DIR/shards/shard-<I>-of-<N>.json

The standard library only (runs with any python3, without the compiled module). Installed with the
scripts (share/safe-ite/scripts); a script next to it imports it after
`sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))`.

    import experiment_layout
    layout = experiment_layout.ExperimentLayout("out")
    layout.run_log("combined", "site", 1, 2)     # out/logs/combined/site/map1_rep2.jsonl
    [r.path for r in layout.run_logs(algorithm="site")]
"""
import os
import re
from typing import List, NamedTuple, Optional

_RUN_LOG_NAME = re.compile(r"map([1-9][0-9]{0,8})_rep([1-9][0-9]{0,8})\.jsonl")
_SHARD_RECORD_NAME = re.compile(r"shard-([1-9][0-9]{0,8})-of-([1-9][0-9]{0,8})\.json")


class RunLogName(NamedTuple):
    map: int
    replicate: int


class ShardRecordName(NamedTuple):
    index: int
    count: int


class RunLog(NamedTuple):
    """A run's trial log found in the folder (ExperimentLayout.run_logs)."""
    condition: str   # the folder below logs/: the damage, or "<damage>+<gap>"
    algorithm: str
    map: int
    replicate: int
    path: str

    @property
    def damage(self) -> str:
        return split_condition(self.condition)[0]

    @property
    def gap(self) -> str:
        return split_condition(self.condition)[1]


def condition(damage: str, gap: str = "") -> str:
    """The folder name of a run's robot below logs/: the damage, or "<damage>+<gap>" with a gap
    (RunSpec::condition in src/pipeline)."""
    return damage + "+" + gap if gap else damage


def split_condition(name: str):
    """(damage, gap) of a condition folder name; gap "" without one."""
    damage, _, gap = name.partition("+")
    return damage, gap


class ExperimentLayout:
    """Every path below an experiment folder DIR (os.path.join, so a relative DIR stays relative)."""

    def __init__(self, dir_):
        self.dir = str(dir_)

    def _in(self, *names) -> str:
        return os.path.join(self.dir, *names)

    def resolved_config(self) -> str:
        return self._in("experiment.yaml")

    def maps_dir(self) -> str:
        return self._in("maps")

    def map(self, k) -> str:
        """The default path of map k (1-based): DIR/maps/map<k>.h5."""
        return self._in("maps", f"map{k}.h5")

    def map_paths(self, exp) -> List[str]:
        """The experiment's map files, from its resolved config `exp` (a dict of experiment.yaml):
        maps.paths where it names one, else the default map(k); as many as maps.seeds (else maps.paths)."""
        maps = exp.get("maps") or {}
        paths = maps.get("paths") or []
        n = len(maps.get("seeds") or []) or len(paths)
        return [paths[i] if i < len(paths) and paths[i] else self.map(i + 1) for i in range(n)]

    def logs_dir(self) -> str:
        return self._in("logs")

    def algorithm_logs(self, condition_, algorithm) -> str:
        return self._in("logs", condition_, algorithm)

    def run_log(self, condition_, algorithm, map_, replicate) -> str:
        """DIR/logs/<condition>/<algorithm>/map<k>_rep<r>.jsonl (condition: see condition())."""
        return os.path.join(self.algorithm_logs(condition_, algorithm), run_log_name(map_, replicate))

    def run_logs(self, condition_=None, algorithm=None, map_=None) -> List[RunLog]:
        """The runs' logs present in the folder, sorted by path; only the names run_log_name writes
        (as the C++ readers take them: "map01_rep1.jsonl" or "notes.jsonl" are not runs' logs).
        condition_, algorithm, map_: only those of that condition folder, algorithm, map."""
        out = []
        for c in _entries(self.logs_dir(), condition_):
            for a in _entries(self._in("logs", c), algorithm):
                folder = self.algorithm_logs(c, a)
                for f in os.listdir(folder):
                    name, path = parse_run_log_name(f), os.path.join(folder, f)
                    if name is None or (map_ is not None and name.map != int(map_)) or not os.path.isfile(path):
                        continue
                    out.append(RunLog(c, a, name.map, name.replicate, path))
        return sorted(out, key=lambda r: r.path)

    def runs_csv(self) -> str:
        return self._in("runs.csv")

    def curves_csv(self) -> str:
        return self._in("curves.csv")

    def timing_json(self) -> str:
        return self._in("timing.json")

    def summary_json(self) -> str:
        return self._in("summary.json")

    def summary_md(self) -> str:
        return self._in("summary.md")

    def videos_dir(self) -> str:
        return self._in("videos")

    def shards_dir(self) -> str:
        return self._in("shards")

    def shard_record(self, index, count) -> str:
        return self._in("shards", shard_record_name(index, count))


def _entries(folder, only=None) -> List[str]:
    """The sub-folders of folder (none if it is missing), or just `only` if it is one; names starting
    with "." are left out."""
    if only is not None:
        return [only] if os.path.isdir(os.path.join(folder, only)) else []
    if not os.path.isdir(folder):
        return []
    return sorted(e for e in os.listdir(folder) if not e.startswith(".") and os.path.isdir(os.path.join(folder, e)))


def run_log_name(map_, replicate) -> str:
    """"map<k>_rep<r>.jsonl", the file name of a run's log in its algorithm's folder."""
    return f"map{map_}_rep{replicate}.jsonl"


def parse_run_log_name(file_name) -> Optional[RunLogName]:
    """The map and replicate of a run's log file name; None for any other name (exactly the names
    run_log_name writes: whole numbers >= 1 without a leading zero)."""
    m = _RUN_LOG_NAME.fullmatch(file_name)
    return RunLogName(int(m.group(1)), int(m.group(2))) if m else None


def shard_record_name(index, count) -> str:
    """"shard-<I>-of-<N>.json", the record of shard I of N."""
    return f"shard-{index}-of-{count}.json"


def parse_shard_record_name(file_name) -> Optional[ShardRecordName]:
    """The index and count of a shard record's file name (1 <= I <= N); None for any other name."""
    m = _SHARD_RECORD_NAME.fullmatch(file_name)
    if not m or int(m.group(1)) > int(m.group(2)):
        return None
    return ShardRecordName(int(m.group(1)), int(m.group(2)))
