#!/usr/bin/env python3
"""scripts/map_stats.py and report.py's map-level statistics against independent recomputations.

- the sign-flip test: 3 maps, the 8 sign patterns written out by hand; random differences against
  an itertools enumeration and scipy.stats.permutation_test; its floor 2 / 2^K; the Monte Carlo
  branch against the exact p;
- the hierarchical bootstrap: its draws against the exact bootstrap distribution, enumerated
  (3 maps of 2, 2 and 3 replicate pairs: every ordered draw of maps, every resample of each drawn
  map's pairs), and the interval against the exact quantiles; seeded draws repeat;
- Holm over damages against a hand example;
- the per-map medians, effects, order and titles of report.summarize_folder on a tiny runs.csv
  written here (with and without the re-validation columns, and a column it does not know).

Usage: test_map_stats.py SCRIPTS_DIR   (exit 0 when every check passes)
"""
import csv
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

sys.path.insert(0, os.path.abspath(sys.argv[1]))
import map_stats  # noqa: E402
import pairwise_stats  # noqa: E402
import report  # noqa: E402

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def brute_sign_flip(d):
    t = abs(sum(d))
    hits = sum(1 for e in itertools.product((1, -1), repeat=len(d))
               if abs(sum(s * v for s, v in zip(e, d))) >= t - 1e-12)
    return hits / 2 ** len(d)


def check_sign_flip():
    # d = (0.3, -0.1, 0.5), observed sum 0.7. The 8 patterns (e1 e2 e3: sum):
    # +++ 0.7, ++- -0.3, +-+ 0.9, +-- -0.1, -++ 0.1, -+- -0.9, --+ 0.3, --- -0.7
    # |sum| >= 0.7: +++, +-+, -+-, --- -> p = 4/8.
    check(math.isclose(map_stats.sign_flip_p([0.3, -0.1, 0.5]), 0.5), "sign flip 3 maps: 4 of 8")
    # All the same sign: only +++ and --- reach |sum| = 6 -> 2/8, the floor 2 / 2^3.
    check(math.isclose(map_stats.sign_flip_p([1.0, 2.0, 3.0]), 0.25), "sign flip 3 maps: 2 of 8")
    check(math.isclose(map_stats.smallest_p([1.0, 2.0, 3.0]), 0.25), "floor 2/2^3")
    # a zero difference: its sign does not matter; |+-2 +-3| >= 5 in 4 of 8; the floor is 2 / 2^2
    check(math.isclose(map_stats.sign_flip_p([0.0, 2.0, 3.0]), 0.5), "sign flip with a zero")
    check(math.isclose(map_stats.smallest_p([0.0, 2.0, 3.0]), 0.5), "floor with a zero")
    check(map_stats.sign_flip_p([0.0, 0.0]) == 1.0, "all zero: p = 1")
    check(math.isnan(map_stats.sign_flip_p([])), "no maps: NaN")
    check(math.isclose(map_stats.smallest_p([1] * 4), 0.125), "4 maps: floor 0.125")
    rng = np.random.default_rng(5)
    from scipy.stats import permutation_test
    for k in (1, 2, 4, 6, 9):
        d = list(np.round(rng.normal(0.3, 1.0, size=k), 2))  # rounded: ties between patterns
        got = map_stats.sign_flip_p(d)
        check(math.isclose(got, brute_sign_flip(d), rel_tol=1e-12), f"sign flip K={k}: {got} vs enumeration")
        if k < 2:
            continue  # scipy wants two or more
        x = np.array(d)
        res = permutation_test((x, np.zeros_like(x)), lambda a, b, axis=-1: np.mean(a - b, axis=axis),
                               permutation_type="samples",
                               n_resamples=np.inf, alternative="two-sided")
        check(math.isclose(got, min(1.0, res.pvalue), rel_tol=1e-9), f"sign flip K={k}: {got} vs scipy {res.pvalue}")
        check(got >= map_stats.smallest_p(d) - 1e-15, f"K={k}: p below the floor")
    # the Monte Carlo branch (beyond EXACT_MAX_MAPS maps) against the exact p, on 8 maps
    d = [0.4, -0.2, 0.1, 0.3, -0.05, 0.25, 0.15, -0.3]
    exact = brute_sign_flip(d)
    saved = map_stats.EXACT_MAX_MAPS
    map_stats.EXACT_MAX_MAPS = 4
    try:
        mc = map_stats.sign_flip_p(d, np.random.default_rng(3))
    finally:
        map_stats.EXACT_MAX_MAPS = saved
    se = math.sqrt(exact * (1 - exact) / map_stats.MONTE_CARLO_DRAWS)
    check(abs(mc - exact) < 5 * se + 1e-4, f"Monte Carlo sign flip {mc} vs exact {exact}")


GROUPS = {  # map: (x, y), pairs by replicate
    1: (np.array([0.20, 0.24]), np.array([0.18, 0.25])),
    2: (np.array([0.10, 0.16]), np.array([0.12, 0.11])),
    3: (np.array([0.30, 0.22, 0.27]), np.array([0.21, 0.23, 0.20])),
}


def exact_bootstrap(groups):
    """Every outcome of the two-stage bootstrap with its probability: [(delta, ratio, prob)]."""
    maps = [groups[m] for m in sorted(groups)]
    K = len(maps)
    per_map = []  # per map: [(median x*, median y*, prob)] over every resample of its pairs
    for x, y in maps:
        R = x.size
        outcomes = []
        for idx in itertools.product(range(R), repeat=R):
            idx = list(idx)
            outcomes.append((float(np.median(x[idx])), float(np.median(y[idx])), 1.0 / R ** R))
        per_map.append(outcomes)
    dist = []
    for slots in itertools.product(range(K), repeat=K):
        p_maps = 1.0 / K ** K
        for combo in itertools.product(*(per_map[k] for k in slots)):
            sx = sum(c[0] for c in combo)
            sy = sum(c[1] for c in combo)
            prob = p_maps * math.prod(c[2] for c in combo)
            dist.append(((sx - sy) / K, sx / sy, prob))
    return dist


def cdf(dist, i, q):
    return sum(p for *v, p in dist if v[i] <= q + 1e-12)


def quantile(dist, i, level):
    acc = 0.0
    for *v, p in sorted(dist, key=lambda t: t[i]):
        acc += p
        if acc >= level - 1e-12:
            return v[i]
    return math.nan


def check_bootstrap():
    dist = exact_bootstrap(GROUPS)
    check(math.isclose(sum(p for *_, p in dist), 1.0, rel_tol=1e-9), "exact bootstrap: probabilities sum to 1")
    n = 200_000
    deltas, ratios = map_stats.bootstrap_draws(GROUPS, "median", n, np.random.default_rng(11))
    mean_exact = sum(v[0] * p for *v, p in [(d, r, p) for d, r, p in dist])
    sd_exact = math.sqrt(sum((d - mean_exact) ** 2 * p for d, r, p in dist))
    check(abs(deltas.mean() - mean_exact) < 5 * sd_exact / math.sqrt(n),
          f"bootstrap mean {deltas.mean()} vs exact {mean_exact}")
    for i, draws in ((0, deltas), (1, ratios)):
        for level in (0.025, 0.1, 0.25, 0.5, 0.75, 0.9, 0.975):
            q = quantile(dist, i, level)
            f_exact, f_mc = cdf(dist, i, q), float(np.mean(draws <= q + 1e-12))
            check(abs(f_mc - f_exact) < 0.006, f"bootstrap {'delta ratio'.split()[i]} CDF at {q}: {f_mc} vs {f_exact}")
    (lo, hi), (rlo, rhi) = map_stats.bootstrap_interval(GROUPS, "median", n, 0.95, np.random.default_rng(11))
    check(quantile(dist, 0, 0.02) - 1e-12 <= lo <= quantile(dist, 0, 0.03) + 1e-12, f"CI low {lo}")
    check(quantile(dist, 0, 0.97) - 1e-12 <= hi <= quantile(dist, 0, 0.98) + 1e-12, f"CI high {hi}")
    check(quantile(dist, 1, 0.02) - 1e-12 <= rlo <= rhi <= quantile(dist, 1, 0.98) + 1e-12, f"ratio CI {rlo} {rhi}")
    # the point estimate: the mean of the per-map median differences, and the ratio of sums
    est, rat = map_stats.effect(GROUPS)
    med = {m: (np.median(x), np.median(y)) for m, (x, y) in GROUPS.items()}
    check(math.isclose(est, np.mean([a - b for a, b in med.values()])), "effect: mean per-map difference")
    check(math.isclose(rat, sum(a for a, _ in med.values()) / sum(b for _, b in med.values())), "effect: ratio")
    # seeded: the same generator seed gives the same interval; the comparison's names pick the stream
    a = map_stats.compare(GROUPS, rng=map_stats.rng_for(1, "d", "a", "b", "m"), draws=2000)
    b = map_stats.compare(GROUPS, rng=map_stats.rng_for(1, "d", "a", "b", "m"), draws=2000)
    c = map_stats.compare(GROUPS, rng=map_stats.rng_for(2, "d", "a", "b", "m"), draws=2000)
    check(a == b, "seeded bootstrap repeats")
    check(a["ci_low"] != c["ci_low"] or a["ci_high"] != c["ci_high"], "another seed, other draws")
    check(a["maps"] == 3 and a["pairs"] == 7 and math.isclose(a["p_smallest"], 0.25), f"compare: {a}")


def check_holm():
    # p = (0.01, 0.04, 0.03, 0.005): sorted 0.005 x4 = 0.02, 0.01 x3 = 0.03, 0.03 x2 = 0.06,
    # 0.04 x1 = 0.04 -> raised to 0.06 (step-down: never below an earlier one)
    got = pairwise_stats.holm([0.01, 0.04, 0.03, 0.005])
    check(np.allclose(got, [0.03, 0.06, 0.06, 0.02], rtol=1e-12), f"holm {got}")
    got = pairwise_stats.holm([0.5, math.nan, 0.6])  # NaN does not count: m = 2
    check(math.isclose(got[0], 1.0) and math.isnan(got[1]) and math.isclose(got[2], 1.0), f"holm NaN {got}")


# A tiny experiment: 2 damages x 2 algorithms x 3 maps x 3 replicates, site faster on most maps.
DAMAGES = ["locked_hip", "combined"]


def tiny_rows(rng):
    rows = []
    for d in DAMAGES:
        for a in ("ite", "site"):
            for k in (1, 2, 3):
                for r in (1, 2, 3):
                    base = 0.1 * k + (0.05 if a == "site" else 0.0) * (1 if k != 2 else -1)
                    speed = round(base + 0.01 * r + float(rng.uniform(0, 0.005)), 4)
                    if a == "ite" and k == 1 and r == 3:
                        speed = ""  # no safe trial: 0 in the medians
                    rows.append({"damage": d, "algorithm": a, "map": k, "replicate": r,
                                 "seed": 1 + 1000 * (k - 1) + r - 1, "best_safe_speed": speed,
                                 "unsafe_trials": (20 if a == "ite" else 3) + r + k, "trials": 30,
                                 "failed_trials": 0, "first_safe_trial": 1, "best_cell": 7, "stop_reason": "budget",
                                 "wall_time_s": 1.0,
                                 "reval_speed": "" if speed == "" else round(speed * 0.97, 4),
                                 "reval_safe_share": "" if speed == "" else (0.8 if a == "ite" else 1.0),
                                 "reval_reruns": 5, "recovered": "" if speed == "" else int(a == "site" or r != 2),
                                 "some_future_column": "x"})
    return rows


def write_folder(d, rows, columns):
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(d, "experiment.yaml"), "w") as f:
        f.write("# Resolved by safe-ite experiment from /x/experiments/tiny.yaml\n"
                "damages: [locked_hip, combined]\nalgorithms: [site, ite]\nreplicates: 3\n")
    with open(os.path.join(d, "timing.json"), "w") as f:
        json.dump({"software": {"version": "0.3.0", "git_commit": "abc", "defaults_fingerprint": "feedbeef"}}, f)


def check_summary(d, rows, with_reval):
    options = report.DEFAULT_OPTIONS._replace(draws=2000, safe_ite="none")
    _, s, _ = report.summarize_folder(d, options)
    check(s["algorithms"] == ["site", "ite"], f"order from experiment.yaml: {s['algorithms']}")
    check(s["damages"] == DAMAGES, f"damages from experiment.yaml: {s['damages']}")
    check(s["algorithm_titles"] == {"site": "site", "ite": "ite"}, f"no registry: names as titles {s}")
    check(s["defaults_fingerprint"] == "feedbeef", "summary.json: defaults_fingerprint from timing.json")
    keys = [m["key"] for m in s["map_level"]["metrics"]]
    want = (["best_safe_speed_no_safe_as_0", "reval_speed", "unsafe_trials", "recovered"] if with_reval
            else ["best_safe_speed_no_safe_as_0", "unsafe_trials"])
    check(keys == want, f"metrics {keys}")
    check(s["revalidation"]["run"] == with_reval, "revalidation flag")
    per_map = {(r["damage"], r["algorithm"], r["map"]): r for r in s["map_level"]["per_map"]}
    check(len(per_map) == 2 * 2 * 3, f"per-map rows: {len(per_map)}")

    def values(dmg, a, k, key):
        out = []
        for r in rows:
            if r["damage"] == dmg and r["algorithm"] == a and r["map"] == k:
                v = r[key]
                out.append(0.0 if v == "" and key in ("best_safe_speed", "reval_speed", "recovered") else float(v))
        return out
    for (dmg, a, k), row in per_map.items():
        check(math.isclose(row["best_safe_speed_no_safe_as_0"], np.median(values(dmg, a, k, "best_safe_speed"))),
              f"per-map median speed {dmg} {a} {k}")
        check(math.isclose(row["unsafe_trials"], np.median(values(dmg, a, k, "unsafe_trials"))), "per-map unsafe")
        if with_reval:
            check(math.isclose(row["reval_speed"], np.median(values(dmg, a, k, "reval_speed"))), "per-map reval")
            check(math.isclose(row["recovered"], np.mean(values(dmg, a, k, "recovered"))), "per-map recovered share")
    effects = s["map_level"]["effects"]
    check(s["map_level"]["comparisons"] == [["ite", "site"]], f"default comparison: {s['map_level']['comparisons']}")
    for e in effects:
        diffs = [per_map[(e["damage"], "ite", k)][e["metric"]] - per_map[(e["damage"], "site", k)][e["metric"]]
                 for k in (1, 2, 3)]
        check(np.allclose(e["per_map_differences"], diffs), f"per-map differences {e['metric']}")
        check(math.isclose(e["effect"], np.mean(diffs)), f"effect {e['metric']}")
        check(math.isclose(e["p_sign_flip"], brute_sign_flip(diffs)), f"p {e['metric']} {e['damage']}")
        check(e["ci_low"] <= e["effect"] + 1e-9 or e["ci_high"] >= e["effect"] - 1e-9, "CI around the effect")
    for key in want:  # Holm over the damages of one comparison and metric
        fam = [e for e in effects if e["metric"] == key]
        check(len(fam) == 2, f"family {key}: {len(fam)}")
        got = [e["p_holm_over_damages"] for e in fam]
        check(np.allclose(got, pairwise_stats.holm([e["p_sign_flip"] for e in fam]), equal_nan=True),
              f"holm over damages {key}")
    _, again, _ = report.summarize_folder(d, options)
    check(report.summary_json_text(s) == report.summary_json_text(again), "summary.json reproducible")
    md = report.markdown(s)
    for needle in ("Map-level effects", "Per-map medians", "Secondary: pairwise tests on pairs of (map, replicate)",
                   "2 / 2^3", "fingerprint feedbeef"):
        check(needle in md, f"summary.md lacks {needle!r}")
    if with_reval:
        check("recovered (share)" in md and "re-validated" in md, "summary.md: both views")
    return s


def check_report(scripts):
    rows = tiny_rows(np.random.default_rng(2))
    base = list(rows[0].keys())[:13]
    with tempfile.TemporaryDirectory() as tmp:
        write_folder(os.path.join(tmp, "plain"), rows, base)
        check_summary(os.path.join(tmp, "plain"), rows, False)
        d = os.path.join(tmp, "reval")
        write_folder(d, rows, list(rows[0].keys()))
        check_summary(d, rows, True)
        with open(os.path.join(d, "algorithms.json"), "w") as f:  # an exported registry: titles from it
            json.dump({"algorithms": [{"name": "ite", "title": "IT&E"}, {"name": "site", "title": "sIT&E"}],
                       "defaults_fingerprint": "0ther"}, f)
        _, s, _ = report.summarize_folder(d, report.DEFAULT_OPTIONS._replace(draws=500))
        check(s["algorithm_titles"] == {"site": "sIT&E", "ite": "IT&E"}, f"titles from algorithms.json: {s}")
        check("another fingerprint (0ther)" in report.markdown(s), "a registry with other defaults is flagged")
        r = subprocess.run([sys.executable, os.path.join(scripts, "report.py"), d, "--quiet", "--bootstrap", "500",
                            "--safe-ite", "none"], capture_output=True, text=True)
        check(r.returncode == 0, f"report.py: {r.stderr}")
        for f in ("fig_comparison.png", "fig_maps.png", "summary.md", "summary.json"):
            check(os.path.exists(os.path.join(d, f)), f"report.py wrote no {f}")
        r = subprocess.run([sys.executable, os.path.join(scripts, "report.py"), d, "--quiet", "--compare", "ite:nope"],
                           capture_output=True, text=True)
        check(r.returncode == 1 and "no runs of 'nope'" in r.stderr, f"--compare unknown: {r.stderr}")


def check_pairwise_family(scripts):
    """Up to ALL_PAIRS_UP_TO algorithms every pair is tested; beyond, only the map-level comparisons."""
    rng = np.random.default_rng(3)
    base = tiny_rows(rng)
    names = ["site", "ite"] + [f"alg{i}" for i in range(report.ALL_PAIRS_UP_TO - 1)]
    for count, want_pairs in ((report.ALL_PAIRS_UP_TO, report.ALL_PAIRS_UP_TO * (report.ALL_PAIRS_UP_TO - 1) // 2),
                              (report.ALL_PAIRS_UP_TO + 1, report.ALL_PAIRS_UP_TO)):
        rows = [dict(r, algorithm=a) for a in names[:count] for r in base if r["algorithm"] == "site"]
        with tempfile.TemporaryDirectory() as d:
            write_folder(d, rows, list(rows[0].keys()))
            _, s, _ = report.summarize_folder(d, report.DEFAULT_OPTIONS._replace(safe_ite="none"))
        pairs = {(t["a"], t["b"]) for t in s["tests"]}
        check(len(s["tests"]) == want_pairs * len(DAMAGES), f"{count} algorithms: {len(s['tests'])} tests")
        if count > report.ALL_PAIRS_UP_TO:
            check(pairs == {tuple(c) for c in s["map_level"]["comparisons"]}, f"tested pairs {sorted(pairs)}")
            check(s.get("pairwise_family") == "map-level comparisons", "pairwise_family recorded")
            check("map-level comparisons only" in report.markdown(s), "summary.md names the family")
        else:
            check("pairwise_family" not in s and "(all algorithm pairs)" in report.markdown(s), "all pairs")


def main():
    warnings.simplefilter("ignore")
    check_sign_flip()
    check_bootstrap()
    check_holm()
    check_report(os.path.abspath(sys.argv[1]))
    check_pairwise_family(os.path.abspath(sys.argv[1]))
    for f in failures:
        print("FAIL:", f)
    print("test_map_stats:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
