"""safe-ite from Python: behavior-performance maps, the simulated robot, ask/tell adaptation
(IT&E, MO-IT&E, sIT&E) with any robot, Gaussian processes and acquisitions, map building.

See docs/python.md. Built for Debian's /usr/bin/python3 (the interpreter with Debian's numpy).
"""

import sys as _sys
from typing import Any, Callable, Dict, Optional

from ._safeite import (  # noqa: F401  (re-exported)
    Adapter,
    BestTrial,
    ConfigError,
    Error,
    EvaluationResult,
    InvalidArgument,
    IoError,
    Map,
    NumericError,
    Prediction,
    Proposal,
    RobotError,
    RobotModel,
    Rerun,
    SimulatedRobot,
    StateError,
    TrialRecord,
    __version__,
    algorithms,
    build_commit,
    build_map,
    gp,
    mix_seed,
)

_sys.modules[__name__ + ".gp"] = gp

# Names of 0.2, kept for one release (CHANGELOG "Renamed").
_RENAMED = {"Robot": "RobotModel"}


def __getattr__(name: str) -> Any:
    if name in _RENAMED:
        import warnings
        warnings.warn("safeite.%s is renamed safeite.%s" % (name, _RENAMED[name]), DeprecationWarning,
                      stacklevel=2)
        return globals()[_RENAMED[name]]
    raise AttributeError("module 'safeite' has no attribute %r" % name)


def run(adapter: Adapter, robot: Callable[[Any], Dict[str, Any]],
        max_trials: Optional[int] = None) -> Dict[str, Any]:
    """Runs trials until the adapter is done (or max_trials more trials): robot(proposal) returns a
    dict of tell()'s arguments (speed, safety, and optionally ok, message, wall_time). Once the run
    is done, the re-runs of the adapter's revalidation plan (none by default): robot(rerun) for each
    safeite.Rerun, as Adapter.revalidate. Returns the adapter's summary."""
    n = 0
    while not adapter.done and (max_trials is None or n < max_trials):
        outcome = robot(adapter.ask())
        if not isinstance(outcome, dict):
            raise TypeError("robot: expected it to return a dict of tell()'s arguments, got "
                            + type(outcome).__name__)
        adapter.tell(**outcome)
        n += 1
    if adapter.done:
        adapter.revalidate(robot)
    return adapter.summary


__all__ = [
    "Adapter", "BestTrial", "ConfigError", "Error", "EvaluationResult", "InvalidArgument", "IoError",
    "Map", "NumericError", "Prediction", "Proposal", "Rerun", "RobotError", "RobotModel", "SimulatedRobot",
    "StateError", "TrialRecord", "__version__", "algorithms", "build_commit", "build_map", "gp",
    "mix_seed", "run",
]
