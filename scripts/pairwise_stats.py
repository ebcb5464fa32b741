"""The pairwise statistics of scripts/report.py: paired tests, effect sizes, Holm's correction.

An experiment's runs are paired: for one damage, the runs of every algorithm with the same
(map, replicate) use the same map and the same replicate seed, so trial t of each meets the same
noise draw (docs/experiment.md, "Statistics"). Two algorithms are therefore compared with the
two-sided Wilcoxon signed-rank test on the differences of paired runs, not with a test for
independent samples.
"""
import math

import numpy as np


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


EXACT_MAX_PAIRS = 500  # above: the normal approximation (the exact one costs O(n^3); 500 pairs take 0.4 s)


def signed_rank_null(doubled_ranks):
    """P(T+ = k / 2) for k = 0..sum(doubled_ranks) under H0: each rank's sign a fair coin.

    T+ is the sum of the ranks of the positive differences; ranks are doubled so that mid-ranks
    (multiples of 1/2) are integers. One convolution per difference: O(n * sum of ranks).
    """
    dist = np.zeros(int(sum(doubled_ranks)) + 1)
    dist[0] = 1.0
    for r in doubled_ranks:
        shifted = np.zeros_like(dist)
        shifted[r:] = dist[:dist.size - r]
        dist = 0.5 * (dist + shifted)
    return dist


def wilcoxon_p(x, y):
    """Two-sided Wilcoxon signed-rank p-value of the paired samples x, y (NaN if there are none).

    Exact up to EXACT_MAX_PAIRS nonzero differences: the permutation distribution of T+ given the
    observed |x - y| (all 2^n sign patterns equally likely under H0). Tied |differences| get
    mid-ranks; zero differences are handled by Pratt's method (ranked with the others, then left out
    of T+ and of the sign patterns). All differences zero: p = 1. Without zero or tied differences
    this is scipy.stats.wilcoxon(x, y, method="exact"); with them scipy 1.10's exact distribution is
    wrong (it truncates T+) and its normal approximation can fall below the smallest attainable p
    for few pairs. Above EXACT_MAX_PAIRS: scipy's normal approximation with the same conventions.
    """
    from scipy.stats import rankdata
    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    if d.size == 0:
        return math.nan
    if np.all(d == 0):
        return 1.0
    nonzero = d != 0
    if nonzero.sum() > EXACT_MAX_PAIRS:
        from scipy.stats import wilcoxon
        return float(wilcoxon(d, zero_method="pratt", method="approx").pvalue)
    doubled = np.rint(2 * rankdata(np.abs(d))).astype(np.int64)  # Pratt: zeros take part in the ranking
    t_plus = int(doubled[d > 0].sum())
    dist = signed_rank_null(doubled[nonzero])
    p = 2.0 * min(dist[:t_plus + 1].sum(), dist[t_plus:].sum())
    return float(min(1.0, p))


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
