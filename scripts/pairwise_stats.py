"""The pairwise statistics of scripts/report.py: paired tests, effect sizes, Holm's correction.

An experiment's runs are paired: for one damage, the runs of every algorithm with the same
(map, replicate) use the same map and the same replicate seed, so trial t of each meets the same
noise draw (docs/experiment.md, "Statistics"). Two algorithms are therefore compared with the
two-sided Wilcoxon signed-rank test on the differences of paired runs, not with a test for
independent samples.
"""
import math
import warnings

import numpy as np

EXACT_MAX_PAIRS = 50  # scipy's own limit for the exact null distribution


def a12(a, b):
    """Vargha-Delaney A12 = P(A > B) + P(A = B) / 2 over all len(a) x len(b) pairs of values.

    0.5: no difference; 1: every value of `a` above every value of `b`. Computed from the mid-ranks
    of the pooled sample (equal to the direct count, test_report_stats.py). NaN if a sample is empty.
    """
    from scipy.stats import rankdata
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.size == 0 or b.size == 0:
        return math.nan
    ranks = rankdata(np.concatenate([a, b]))  # mid-ranks: a tie counts half
    rank_sum = float(ranks[:a.size].sum())
    return (rank_sum - a.size * (a.size + 1) / 2) / (a.size * b.size)


def pair_by_key(runs_a, runs_b, key, value):
    """The values of the runs of `a` and `b` with the same key(run), in key order.

    Runs present in only one of the two are left out (their number is len(runs) - len(pairs)).
    Raises ValueError on a key that occurs twice in one sample: the pairing would be ambiguous.
    """
    def by_key(runs):
        out = {}
        for r in runs:
            k = key(r)
            if k in out:
                raise ValueError(f"two runs with the same (map, replicate) {k}")
            out[k] = value(r)
        return out
    va, vb = by_key(runs_a), by_key(runs_b)
    keys = sorted(set(va) & set(vb))
    return np.array([va[k] for k in keys], dtype=float), np.array([vb[k] for k in keys], dtype=float)


def wilcoxon_method(x, y):
    """'exact' when scipy's exact null distribution is right for the differences, else 'approx'.

    scipy 1.10's exact distribution assumes ranks 1..n: with zero differences or tied |x - y| it
    would be wrong (scipy truncates the mid-rank sum), so those use the normal approximation with
    the tie and zero corrections.
    """
    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    nonzero = np.abs(d[d != 0])
    ties = np.unique(nonzero).size < nonzero.size
    return "exact" if d.size <= EXACT_MAX_PAIRS and not ties and nonzero.size == d.size else "approx"


def wilcoxon_p(x, y):
    """Two-sided Wilcoxon signed-rank p-value of the paired samples x, y (NaN if there are none).

    Zero differences: Pratt's method (they take part in ranking the |differences|, then their ranks
    are dropped). Tied |differences| get mid-ranks. No continuity correction. All differences zero:
    p = 1 (no evidence of a difference).
    """
    from scipy.stats import wilcoxon
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.size == 0:
        return math.nan
    if np.all(x == y):
        return 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "sample size too small for normal approximation": said in the docs
        res = wilcoxon(x, y, zero_method="pratt", alternative="two-sided", method=wilcoxon_method(x, y))
    return float(res.pvalue)


def holm(pvalues):
    """Holm's step-down adjusted p-values, in the input order; NaN entries stay NaN and do not count.

    With the m finite p-values sorted, p_(1) <= ... <= p_(m), the adjusted p_(i) is
    max over j <= i of min(1, (m - j + 1) p_(j)). Valid under any dependence between the tests.
    """
    p = np.asarray(pvalues, dtype=float)
    out = np.full(p.shape, math.nan)
    idx = np.flatnonzero(~np.isnan(p))
    order = idx[np.argsort(p[idx], kind="stable")]
    m = order.size
    running = 0.0
    for i, k in enumerate(order):
        running = max(running, min(1.0, (m - i) * p[k]))
        out[k] = running
    return [float(v) for v in out]
