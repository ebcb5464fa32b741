"""Map-level statistics of an experiment (scripts/report.py): the map is the unit of inference.

An experiment runs every algorithm on K maps x R noise replicates. The replicates of one map share
that map (its prior, its threshold, which of its cells are fast and safe), so the K x R runs of an
algorithm are not K x R independent draws: a claim about maps in general rests on K maps. This
module compares two algorithms a and b on one damage at the level of the maps
(docs/experiment.md, "Statistics"):

- per map k, the runs of a and b are paired by replicate (same map, same noise seed); the per-map
  statistic s_k is the median (or, for a share such as `recovered`, the mean) over the paired
  replicates of map k, and the per-map difference is D_k = s_k(a) - s_k(b);
- the effect is the mean over maps of the per-map differences, mean_k D_k, and for speeds also the
  ratio sum_k s_k(a) / sum_k s_k(b) (the mean per-map median of a over that of b);
- its confidence interval is a two-stage (hierarchical) percentile bootstrap: draw K maps with
  replacement, then within each drawn map its R_k replicate pairs with replacement (a and b of one
  replicate stay together), recompute the effect; the interval is the (1 - level)/2 and
  (1 + level)/2 quantiles of the draws (seeded generator: the page is reproducible);
- the test is the exact two-sided sign-flip permutation test over maps on mean_k D_k: under the
  null hypothesis each D_k is as likely positive as negative, so the 2^K sign patterns are equally
  likely; p = P(|sum_k e_k D_k| >= |sum_k D_k|). Its smallest value is 2 / 2^K (K maps with nonzero
  differences): 0.125 for 4 maps, whatever the effect.

Beyond EXACT_MAX_MAPS maps the test draws MONTE_CARLO_DRAWS random sign patterns instead (seeded),
p = (1 + hits) / (1 + draws).
"""
import hashlib
import math

import numpy as np

EXACT_MAX_MAPS = 22          # 2^22 sums of 8 bytes: 32 MB
MONTE_CARLO_DRAWS = 200_000
BOOTSTRAP_DRAWS = 10_000
BOOTSTRAP_LEVEL = 0.95
BOOTSTRAP_SEED = 1
CHUNK_VALUES = 4_000_000     # replicate indices drawn at once (memory bound of the bootstrap)

AGGREGATES = {"median": np.median, "mean": np.mean}


def rng_for(seed, *names):
    """A generator seeded by `seed` and the names of one comparison (damage, pair, metric), so that
    each comparison's draws do not depend on which other comparisons the report makes."""
    digest = hashlib.sha256("\0".join(str(n) for n in names).encode()).digest()
    return np.random.default_rng([int(seed), int.from_bytes(digest[:8], "little")])


def pair_by_map(runs_a, runs_b, key, value):
    """{map: (x, y)}: the values of the runs of a and b with the same (map, replicate), replicates in
    order; pairs where either value is NaN (no value for this metric) are left out, and so is a map
    left without pairs. `key(run)` is (map, replicate); a key twice in one sample is a ValueError."""
    def by_key(runs):
        out = {}
        for r in runs:
            k = key(r)
            if k in out:
                raise ValueError(f"two runs with the same (map, replicate) {k}")
            out[k] = value(r)
        return out
    va, vb = by_key(runs_a), by_key(runs_b)
    groups = {}
    for k in sorted(set(va) & set(vb)):
        x, y = va[k], vb[k]
        if math.isnan(x) or math.isnan(y):
            continue
        groups.setdefault(k[0], ([], []))
        groups[k[0]][0].append(x)
        groups[k[0]][1].append(y)
    return {m: (np.array(x, dtype=float), np.array(y, dtype=float)) for m, (x, y) in groups.items()}


def per_map_differences(groups, aggregate="median"):
    """D_k = s_k(x) - s_k(y) for each map of `groups` ({map: (x, y)}), in map order."""
    agg = AGGREGATES[aggregate]
    return np.array([agg(x) - agg(y) for _, (x, y) in sorted(groups.items())], dtype=float)


def effect(groups, aggregate="median"):
    """(mean_k D_k, sum_k s_k(x) / sum_k s_k(y)); NaN when there is no map (the ratio: when the
    denominator is 0)."""
    if not groups:
        return math.nan, math.nan
    agg = AGGREGATES[aggregate]
    sx = np.array([agg(x) for _, (x, _y) in sorted(groups.items())])
    sy = np.array([agg(y) for _, (_x, y) in sorted(groups.items())])
    return float(np.mean(sx - sy)), ratio(sx.sum(), sy.sum())


def ratio(num, den):
    return float(num / den) if den != 0 else math.nan


def bootstrap_draws(groups, aggregate, draws, rng):
    """The two-stage bootstrap distribution: (mean_k D*_k, sum s*(x) / sum s*(y)) for each draw, as
    two arrays of `draws` values. Each draw takes K maps with replacement and, independently for
    each map drawn, its R_k replicate pairs with replacement."""
    agg = AGGREGATES[aggregate]
    maps = [groups[m] for m in sorted(groups)]
    K = len(maps)
    longest = max(x.size for x, _ in maps)
    chunk = max(1, CHUNK_VALUES // (K * longest))
    deltas, ratios = [], []
    for start in range(0, draws, chunk):
        n = min(chunk, draws - start)
        slots = rng.integers(0, K, size=(n, K))
        sx = np.empty((n, K))
        sy = np.empty((n, K))
        for k, (x, y) in enumerate(maps):
            mask = slots == k
            count = int(mask.sum())
            if count == 0:
                continue
            idx = rng.integers(0, x.size, size=(count, x.size))
            sx[mask] = agg(x[idx], axis=1)
            sy[mask] = agg(y[idx], axis=1)
        deltas.append((sx - sy).mean(axis=1))
        den = sy.sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios.append(np.where(den != 0, sx.sum(axis=1) / np.where(den != 0, den, 1.0), np.nan))
    return np.concatenate(deltas), np.concatenate(ratios)


def percentile_interval(samples, level):
    """The (1 - level)/2 and (1 + level)/2 quantiles of the finite samples (NaN, NaN if none)."""
    s = np.asarray(samples, dtype=float)
    s = s[np.isfinite(s)]
    if s.size == 0:
        return math.nan, math.nan
    lo, hi = np.percentile(s, [50 * (1 - level), 50 * (1 + level)])
    return float(lo), float(hi)


def bootstrap_interval(groups, aggregate="median", draws=BOOTSTRAP_DRAWS, level=BOOTSTRAP_LEVEL, rng=None):
    """((lo, hi) of mean_k D_k, (lo, hi) of the ratio): the percentile intervals of the two-stage
    bootstrap. All NaN without maps."""
    if not groups:
        return (math.nan, math.nan), (math.nan, math.nan)
    rng = rng if rng is not None else np.random.default_rng(BOOTSTRAP_SEED)
    deltas, ratios = bootstrap_draws(groups, aggregate, draws, rng)
    return percentile_interval(deltas, level), percentile_interval(ratios, level)


def sign_flip_sums(d):
    """All 2^n sums sum_k e_k d_k, e_k in {-1, +1} (one per sign pattern, with repeats)."""
    sums = np.zeros(1)
    for v in d:
        sums = np.concatenate([sums + v, sums - v])
    return sums


def sign_flip_p(d, rng=None):
    """Two-sided sign-flip permutation p of the per-map differences `d` (NaN if there are none; 1 if
    they are all 0): P(|sum e_k d_k| >= |sum d_k|) over the 2^n equally likely sign patterns, exact
    up to EXACT_MAX_MAPS differences, else over MONTE_CARLO_DRAWS random patterns (seeded)."""
    d = np.asarray(d, dtype=float)
    if d.size == 0:
        return math.nan
    if np.all(d == 0):
        return 1.0
    t = abs(float(d.sum()))
    tol = 1e-9 * float(np.abs(d).sum())  # the observed pattern and its mirror count, whatever rounding
    if d.size <= EXACT_MAX_MAPS:
        return float(np.mean(np.abs(sign_flip_sums(d)) >= t - tol))
    rng = rng if rng is not None else np.random.default_rng(BOOTSTRAP_SEED)
    hits = 0
    done = 0
    while done < MONTE_CARLO_DRAWS:
        n = min(MONTE_CARLO_DRAWS - done, max(1, CHUNK_VALUES // d.size))
        signs = rng.integers(0, 2, size=(n, d.size)) * 2 - 1
        hits += int(np.sum(np.abs(signs @ d) >= t - tol))
        done += n
    return (1 + hits) / (1 + MONTE_CARLO_DRAWS)


def smallest_p(d):
    """The smallest two-sided p the sign-flip test can give with these differences: 2 / 2^n for n
    nonzero ones (1 when all are 0), whatever their size."""
    n = int(np.count_nonzero(np.asarray(d, dtype=float)))
    return min(1.0, 2.0 / 2 ** n)


def compare(groups, aggregate="median", draws=BOOTSTRAP_DRAWS, level=BOOTSTRAP_LEVEL, rng=None):
    """Everything of one map-level comparison, as a dict (NaN where there is no value)."""
    d = per_map_differences(groups, aggregate)
    est, rat = effect(groups, aggregate)
    (lo, hi), (rlo, rhi) = bootstrap_interval(groups, aggregate, draws, level, rng)
    return {"maps": len(groups), "pairs": int(sum(x.size for x, _ in groups.values())),
            "per_map_differences": [float(v) for v in d],
            "effect": est, "ci_low": lo, "ci_high": hi,
            "ratio": rat, "ratio_ci_low": rlo, "ratio_ci_high": rhi,
            "p_sign_flip": sign_flip_p(d, rng), "p_smallest": smallest_p(d) if d.size else math.nan}
