"""Batch evaluation releases the GIL: another Python thread runs during it, and two Python threads
evaluating at once finish faster than one after the other (a speed-up with 2 threads)."""

import os
import threading
import time

import numpy as np
import pytest


def batch(robot, n=24):
    rng = np.random.default_rng(0)
    return rng.random((n, robot.num_params))


def test_other_threads_run_during_a_batch(robot):
    params = batch(robot)
    inside = {}

    def work():
        inside["before"] = counter[0]
        robot.evaluate_batch(params, threads=1, duration=1.0)
        inside["after"] = counter[0]

    counter = [0]
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        counter[0] += 1
    t.join()
    # With the GIL held, the counting loop could not run while the batch did.
    assert inside["after"] - inside["before"] > 10000


def test_two_python_threads_speed_up(robot):
    if (os.cpu_count() or 1) < 2:
        pytest.skip(f"needs 2 cores to run two threads at once; this machine has {os.cpu_count() or 1}")
    params = batch(robot)

    def one():
        robot.evaluate_batch(params, threads=1, duration=1.0)

    best = 0.0
    for _ in range(3):  # best of 3: the machine is shared
        t0 = time.perf_counter()
        one()
        one()
        serial = time.perf_counter() - t0
        threads = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - t0
        best = max(best, serial / parallel)
        if best > 1.5:
            break
    load = os.getloadavg()[0]
    print(f"speed-up with 2 Python threads: {best:.2f} (load average {load:.1f}, {os.cpu_count()} cores)")
    if load > (os.cpu_count() or 1) - 0.5 and best <= 1.3:
        # Other processes hold the cores: two threads cannot run at once, whoever holds the GIL.
        pytest.skip(f"machine busy (load {load:.1f}): speed-up {best:.2f} not conclusive")
    assert best > 1.3
