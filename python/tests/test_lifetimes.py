"""Reference counts and lifetimes: a map's arrays are views that keep the map alive; proposals,
records and posteriors are copies that outlive their adapter or GP."""

import gc
import sys
import weakref

import numpy as np

import safeite
from safeite import gp


def test_arrays_keep_the_map_alive(small_map_path):
    m = safeite.Map.load(str(small_map_path))
    expected = np.array(m.solutions)  # a copy, for comparison
    before = sys.getrefcount(m)
    arrays = [m.descriptors, m.objectives, m.measures, m.solutions, m.cells]
    assert sys.getrefcount(m) == before + len(arrays)  # each view holds one reference
    assert all(a.base is not None for a in arrays)
    assert not np.shares_memory(arrays[0], expected)
    alive = weakref.ref(m)
    del m
    gc.collect()
    assert alive() is not None  # the arrays keep it
    np.testing.assert_array_equal(arrays[3], expected)
    sl = arrays[3][2:5, 1:]
    del arrays
    gc.collect()
    assert alive() is not None  # even a slice of a view does
    np.testing.assert_array_equal(sl, expected[2:5, 1:])
    del sl
    gc.collect()
    assert alive() is None  # and nothing else


def test_views_do_not_copy(small_map):
    a, b = small_map.solutions, small_map.solutions
    assert np.shares_memory(a, b)
    assert a.ctypes.data == b.ctypes.data


def test_adapter_keeps_its_map_and_records_outlive_it(small_map_path):
    m = safeite.Map.load(str(small_map_path))
    n, solutions = len(m), np.array(m.solutions)
    ad = safeite.Adapter(m, trials=2)
    del m
    gc.collect()
    # The adapter shares the C++ map: a new Python handle on it sees the same elites.
    assert len(ad.map) == n
    np.testing.assert_array_equal(ad.map.solutions, solutions)
    p = ad.ask()
    rec = ad.tell(speed=0.1, safety=1.0)
    del ad
    gc.collect()
    assert p.params.shape == (37,) and rec.trial == 1 and rec.predictions["speed"].sigma >= 0
    np.testing.assert_array_equal(p.params, solutions[p.candidate])


def test_posterior_is_a_copy():
    g = gp.CandidateGP(np.eye(3), np.zeros(3))
    post = g.posterior()
    mean = post.mean
    g.add(0, 1.0)
    assert mean[0] == 0.0 and g.posterior().mean[0] > 0.5
    del g
    gc.collect()
    assert post.mean[0] == 0.0


def test_robot_results_outlive_the_robot():
    r = safeite.RobotModel()
    ref = r.reference
    res = r.evaluate(ref, duration=0.5)
    del r
    gc.collect()
    assert res.valid and len(res.contacts) == 4 and ref.shape == (37,)
