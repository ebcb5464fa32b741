#!/usr/bin/python3
"""Figures, tables and statistics of a `safe-ite experiment` output folder.

Reads DIR/runs.csv (one row per adaptation run), DIR/experiment.yaml (the order of the algorithms
and damages), DIR/timing.json (the software that ran, with the algorithm defaults' fingerprint)
and, when present, DIR/curves.csv or DIR/curves.csv.gz (best safe speed after each trial), and writes into DIR:
  - fig_comparison.png : like the paper's Fig. 2 — best safe speed (as measured, and as
                         re-validated when runs.csv has the re-validation columns), then unsafe
                         trials, one column per damage, every run a point, medians marked;
  - fig_maps.png       : per damage, each map's median of every metric for each algorithm, one
                         line per map (the map is the unit of inference);
  - fig_curves.png     : median best safe speed against trial number, one panel per damage;
  - summary.md         : medians and quartiles per damage x algorithm; the map-level effects
                         (paired difference of per-map medians, hierarchical bootstrap interval over
                         maps, sign-flip test over maps, Holm over damages; scripts/map_stats.py);
                         the per-map medians; and, as a secondary table, the two-sided Wilcoxon
                         signed-rank tests on pairs of (map, replicate) with Holm-corrected p-values
                         and Vargha-Delaney A12 (scripts/pairwise_stats.py);
  - summary.json       : the same numbers, for tools (null where there is no value).
Algorithm titles and colours: scripts/algorithm_info.py (no list of algorithms here).
Usage: report.py DIR [--quiet] [--safe-ite PATH] [--compare A:B ...] [--bootstrap N] [--seed S] [--level L]
"""
import argparse
import csv
import json
import math
import os
import sys
import textwrap
import warnings
from collections import OrderedDict, defaultdict, namedtuple

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import algorithm_info  # noqa: E402  (same folder)
import map_stats  # noqa: E402  (same folder)
import pairwise_stats  # noqa: E402  (same folder)

# The crawler's damages in the paper's numbering (1-4): the order when experiment.yaml is absent.
DAMAGE_ORDER = ["locked_shoulder", "locked_hip", "locked_shoulder_angled_elbow", "combined"]
REQUIRED = ["damage", "algorithm", "map", "replicate", "best_safe_speed", "unsafe_trials", "trials"]

# The re-validation of each run's deployed gait (docs/adaptation.md, "Re-validation") appends columns
# to runs.csv after its first 13 (docs/experiment.md, "runs.csv"); files with and without them are
# read alike.
REVALIDATION_SPEEDS = ("reval_speed", "reval_noise_free_speed")
REVALIDATION_SHARES = ("reval_safe_share",)
RECOVERED = "recovered"

Options = namedtuple("Options", "draws seed level compare safe_ite")
DEFAULT_OPTIONS = Options(map_stats.BOOTSTRAP_DRAWS, map_stats.BOOTSTRAP_SEED, map_stats.BOOTSTRAP_LEVEL, None, None)


def fail(msg):
    print(f"report: error: {msg}", file=sys.stderr)
    sys.exit(1)


def revalidation_columns(fieldnames):
    """{"speeds": [...], "safe_shares": [...], "recovered": name or None} among runs.csv's columns."""
    names = list(fieldnames or [])
    return {"speeds": [c for c in REVALIDATION_SPEEDS if c in names],
            "safe_shares": [c for c in REVALIDATION_SHARES if c in names],
            "recovered": RECOVERED if RECOVERED in names else None}


def has_revalidation(reval):
    return bool(reval["speeds"] or reval["safe_shares"] or reval["recovered"])


def parse_flag(text):
    t = text.strip().lower()
    if t in ("1", "true", "yes"):
        return 1.0
    if t in ("0", "false", "no"):
        return 0.0
    return float(t)  # ValueError names the text


def parse_revalidation(row, reval):
    """The re-validation values of one row, as floats. Empty: 0 when the run had no safe trial
    (nothing to deploy, as best_safe_speed counts it), else NaN (not re-validated)."""
    none = math.isnan(row["best_safe_speed"])
    for c in reval["speeds"] + reval["safe_shares"] + ([reval["recovered"]] if reval["recovered"] else []):
        text = row.get(c) or ""
        if text.strip() == "":
            row[c] = 0.0 if none else math.nan
        else:
            row[c] = parse_flag(text) if c == reval["recovered"] else float(text)


def condition(row):
    """What a run's statistics group by: its damage, or "<damage>+<gap>" when the experiment lists
    gap profiles (a `gap` column; the name of the run's log folder), so gaps are never pooled."""
    gap = row.get("gap")
    return f"{row['damage']}+{gap}" if gap else row["damage"]


def read_runs(path, with_columns=False):
    """The rows of runs.csv with numbers parsed; with_columns: (rows, re-validation columns)."""
    if not os.path.exists(path):
        fail(f"{path}: no such file (is this an experiment output folder?)")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
        if missing:
            fail(f"{path}: missing columns {', '.join(missing)}")
        reval = revalidation_columns(reader.fieldnames)
        rows = []
        for i, row in enumerate(reader, start=2):
            try:
                row["best_safe_speed"] = float(row["best_safe_speed"]) if row["best_safe_speed"] != "" else math.nan
                row["unsafe_trials"] = int(row["unsafe_trials"])
                row["trials"] = int(row["trials"])
                row["map"] = int(row["map"])  # with replicate, the key that pairs runs across algorithms
                row["replicate"] = int(row["replicate"])
                parse_revalidation(row, reval)
                row["damage"] = condition(row)
            except ValueError as e:
                fail(f"{path}: line {i}: {e}")
            rows.append(row)
    if not rows:
        fail(f"{path}: no runs")
    return (rows, reval) if with_columns else rows


def ordered(values, order):
    known = [v for v in order if v in values]
    return known + sorted(v for v in values if v not in order)


def quartiles(x):
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    if x.size == 0:
        return (math.nan, math.nan, math.nan)
    q1, med, q3 = np.percentile(x, [25, 50, 75])
    return (float(q1), float(med), float(q3))


def mean_or_nan(x):
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    return float(x.mean()) if x.size else math.nan


def mann_whitney(a, b):
    from scipy.stats import mannwhitneyu
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    a = a[~np.isnan(a)]
    b = b[~np.isnan(b)]
    if a.size == 0 or b.size == 0:
        return math.nan
    if np.all(a == a[0]) and np.all(b == a[0]):
        return 1.0
    return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)


# Up to this many algorithms (28 pairs) the pairwise tests cover every pair; beyond, only the map-level
# comparisons: 14 algorithms make 91 pairs, a Holm family nobody asked about that is needlessly
# conservative, and a summary.json over 1 MB.
ALL_PAIRS_UP_TO = 8
# The metrics of the paired tests: every run has a value (no safe trial: speed 0, nothing usable).
PAIRED_METRICS = ("best_safe_speed_no_safe_as_0", "unsafe_trials")
SECONDARY_LABEL = ("pairs of (map, replicate); the replicates share a map, so these p-values describe these maps "
                   "and this noise model, not robots in general")
STATISTICS = OrderedDict(
    pairing="runs of two algorithms with the same damage, map and replicate (same map, same replicate "
            "seed, so the same noise draw in every trial)",
    test="secondary: " + SECONDARY_LABEL + ". Two-sided Wilcoxon signed-rank on the paired differences, exact up "
         "to 500 pairs (the permutation distribution of the signed ranks given the |differences|; beyond, the "
         "normal approximation), mid-ranks for ties, Pratt's method for zero differences; all differences zero: "
         "p = 1",
    holm_family="per damage and metric: the tests of all algorithm pairs",
    a12="Vargha-Delaney A12 = P(a > b) + P(a = b)/2 over all runs of a and b (a is the pair's first algorithm)",
    legacy="p_best_safe_speed, p_unsafe_trials: two-sided Mann-Whitney U, unpaired, uncorrected; "
           "p_best_safe_speed and a12_best_safe_speed use only the runs with a safe trial",
)


def map_level_statistics(options):
    return OrderedDict(
        unit="the map: each map's runs share its prior, threshold and cells, so K maps x R replicates are K "
             "independent units, not K x R",
        per_map="per map, the median over its replicates (for a share such as `recovered`: the mean)",
        effect="mean over maps of the per-map difference s_k(a) - s_k(b), the runs of a and b paired by replicate "
               "within each map; for speeds also the ratio sum_k s_k(a) / sum_k s_k(b)",
        interval=f"{100 * options.level:g}% two-stage percentile bootstrap: maps drawn with replacement, then each "
                 f"drawn map's replicate pairs with replacement; {options.draws} draws, numpy default_rng seeded "
                 f"with {options.seed} and the comparison's names",
        test="two-sided sign-flip permutation test over maps on the per-map differences (exact: all 2^K sign "
             f"patterns, up to {map_stats.EXACT_MAX_MAPS} maps); its smallest p is 2 / 2^K (0.125 for 4 maps)",
        holm_family="per comparison and metric: its tests on the damages (a claim over all damages)",
    )


Metric = namedtuple("Metric", "key label short kind aggregate digits")


def metrics_of(reval):
    """The map-level metrics: best safe speed as measured (and as re-validated), unsafe trials, and
    the share of runs recovered, as far as runs.csv has them."""
    out = [Metric("best_safe_speed_no_safe_as_0", "best safe speed as measured (m/s, no safe trial as 0)",
                  "speed, measured (m/s)", "speed", "median", 3)]
    for c in reval["speeds"]:
        out.append(Metric(c, f"best safe speed as re-validated (m/s, `{c}`, no safe trial as 0)",
                          f"speed, re-validated (m/s; {c})", "speed", "median", 3))
    out.append(Metric("unsafe_trials", "unsafe trials", "unsafe trials", "count", "median", 1))
    if reval["recovered"]:
        out.append(Metric(reval["recovered"], f"runs recovered (`{reval['recovered']}`: the deployed gait safe on "
                                              "re-test), share", "recovered (share)", "share", "mean", 2))
    return out


def speed_or_0(r):
    return 0.0 if math.isnan(r["best_safe_speed"]) else r["best_safe_speed"]


def metric_value(r, metric):
    return speed_or_0(r) if metric == "best_safe_speed_no_safe_as_0" else float(r[metric])


def pair_key(r):
    return (int(r["map"]), int(r["replicate"]))


def pair_test(ga, gb):
    """The statistics of one pair of algorithms on one damage (Holm's p added by summarize)."""
    t = OrderedDict()
    safe_a = [r["best_safe_speed"] for r in ga if not math.isnan(r["best_safe_speed"])]
    safe_b = [r["best_safe_speed"] for r in gb if not math.isnan(r["best_safe_speed"])]
    t["p_best_safe_speed"] = mann_whitney(safe_a, safe_b)
    t["p_unsafe_trials"] = mann_whitney([r["unsafe_trials"] for r in ga], [r["unsafe_trials"] for r in gb])
    t["a12_best_safe_speed"] = pairwise_stats.a12(safe_a, safe_b)
    for metric in PAIRED_METRICS:
        x, y = pairwise_stats.pair_by_key(ga, gb, pair_key, lambda r: metric_value(r, metric))
        t["pairs"] = int(x.size)
        t[f"p_wilcoxon_{metric}"] = pairwise_stats.wilcoxon_p(x, y)
        t[f"a12_{metric}"] = pairwise_stats.a12([metric_value(r, metric) for r in ga],
                                                [metric_value(r, metric) for r in gb])
        t[f"zero_differences_{metric}"] = int(np.sum(x == y))
    return t


def default_comparisons(algos):
    """Each algorithm against `site` (else against the first algorithm), and `site-budget` against
    `site-stop-b` (its baseline: sIT&E that stops taking risks after B unsafe trials) when both ran."""
    if not algos:
        return []
    ref = "site" if "site" in algos else algos[0]
    out = [(a, ref) for a in algos if a != ref]
    if "site-budget" in algos and "site-stop-b" in algos:
        out.append(("site-budget", "site-stop-b"))
    return out


def parse_comparisons(specs, algos):
    out = []
    for s in specs:
        a, sep, b = s.partition(":")
        if not sep or not a or not b:
            fail(f"--compare {s!r}: expected A:B (two algorithm names)")
        for x in (a, b):
            if x not in algos:
                fail(f"--compare {s!r}: no runs of {x!r} (algorithms: {', '.join(algos)})")
        out.append((a, b))
    return out


def cell_of(groups, d, a, reval):
    g = groups.get((d, a), [])
    if not g:
        return None
    speeds = [r["best_safe_speed"] for r in g]
    c = OrderedDict(damage=d, algorithm=a, runs=len(g),
                    best_safe_speed=quartiles(speeds), unsafe_trials=quartiles([r["unsafe_trials"] for r in g]),
                    runs_without_safe_trial=sum(1 for s in speeds if math.isnan(s)),
                    best_safe_speed_no_safe_as_0=quartiles([speed_or_0(r) for r in g]))
    for col in reval["speeds"]:
        c[col] = quartiles([r[col] for r in g])  # the run without a safe trial as 0
    for col in reval["safe_shares"]:
        c[col] = mean_or_nan([r[col] for r in g])
    if reval["recovered"]:
        verdicts = [r[reval["recovered"]] for r in g if not math.isnan(r[reval["recovered"]])]
        c[reval["recovered"]] = mean_or_nan(verdicts)
        c["runs_recovered"] = int(sum(verdicts))  # of runs_with_verdict: re-validated, or no safe trial
        c["runs_with_verdict"] = len(verdicts)
    return c


def tested_pairs(algos, comparisons):
    """The pairs of the pairwise tests: every pair of a few algorithms, else the map-level comparisons."""
    if len(algos) <= ALL_PAIRS_UP_TO:
        return "all pairs", [(a, b) for i, a in enumerate(algos) for b in algos[i + 1:]]
    return "map-level comparisons", list(comparisons)


def pairwise_family(groups, d, pairs):
    family = []
    for a, b in pairs:
        ga, gb = groups.get((d, a), []), groups.get((d, b), [])
        if not ga or not gb:
            continue
        try:
            t = pair_test(ga, gb)
        except ValueError as e:
            fail(f"runs.csv: damage {d}, {a} vs {b}: {e}")
        family.append(OrderedDict([("damage", d), ("a", a), ("b", b)] + list(t.items())))
    for metric in PAIRED_METRICS:  # Holm within each family: this damage, this metric
        adjusted = pairwise_stats.holm([t[f"p_wilcoxon_{metric}"] for t in family])
        for t, p in zip(family, adjusted):
            t[f"p_holm_{metric}"] = p
    return family


def per_map_rows(groups, damages, algos, metrics):
    """Each (damage, algorithm, map): its runs and each metric's per-map median (share: mean)."""
    out = []
    for d in damages:
        for a in algos:
            by_map = defaultdict(list)
            for r in groups.get((d, a), []):
                by_map[r["map"]].append(r)
            for k in sorted(by_map):
                row = OrderedDict(damage=d, algorithm=a, map=k, runs=len(by_map[k]))
                for m in metrics:
                    v = np.array([metric_value(r, m.key) for r in by_map[k]], dtype=float)
                    v = v[~np.isnan(v)]
                    row[m.key] = float(map_stats.AGGREGATES[m.aggregate](v)) if v.size else math.nan
                out.append(row)
    return out


def map_effects(groups, damages, comparisons, metrics, options):
    """The map-level comparisons, Holm-corrected over the damages of each comparison and metric."""
    out = []
    for a, b in comparisons:
        for m in metrics:
            family = []
            for d in damages:
                ga, gb = groups.get((d, a), []), groups.get((d, b), [])
                if not ga or not gb:
                    continue
                try:
                    by_map = map_stats.pair_by_map(ga, gb, pair_key, lambda r: metric_value(r, m.key))
                except ValueError as e:
                    fail(f"runs.csv: damage {d}, {a} vs {b}: {e}")
                rng = map_stats.rng_for(options.seed, d, a, b, m.key)
                e = map_stats.compare(by_map, m.aggregate, options.draws, options.level, rng)
                if m.kind != "speed":
                    for k in ("ratio", "ratio_ci_low", "ratio_ci_high"):
                        e[k] = math.nan
                family.append(OrderedDict([("damage", d), ("a", a), ("b", b), ("metric", m.key),
                                           ("aggregate", m.aggregate)] + list(e.items())))
            for t, p in zip(family, pairwise_stats.holm([t["p_sign_flip"] for t in family])):
                t["p_holm_over_damages"] = p
                t["p_holm_smallest"] = min(1.0, len(family) * t["p_smallest"]) if not math.isnan(t["p_smallest"]) \
                    else math.nan
            out += family
    return out


def read_timing(dir_):
    path = os.path.join(dir_, "timing.json") if dir_ else ""
    if path and os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return {}


def summarize(rows, reval=None, algorithms=None, damage_order=(), options=DEFAULT_OPTIONS, timing=None):
    """Every number of the report, as an OrderedDict (summary.json)."""
    reval = reval or revalidation_columns([])
    names = {r["algorithm"] for r in rows}
    algorithms = algorithms or algorithm_info.Algorithms(names)
    damages = ordered({r["damage"] for r in rows}, list(damage_order) or DAMAGE_ORDER)
    algos = [a for a in algorithms.order if a in names]
    groups = defaultdict(list)
    for r in rows:
        groups[(r["damage"], r["algorithm"])].append(r)
    metrics = metrics_of(reval)
    comparisons = parse_comparisons(options.compare, algos) if options.compare else default_comparisons(algos)
    software = (timing or {}).get("software", {})
    out = OrderedDict(damages=damages, algorithms=algos,
                      algorithm_titles=OrderedDict((a, algorithms.label(a)) for a in algos),
                      algorithm_titles_from=algorithms.source,
                      software=software or None,
                      defaults_fingerprint=software.get("defaults_fingerprint"),
                      defaults_fingerprint_of_registry=algorithms.fingerprint,
                      revalidation=OrderedDict(run=has_revalidation(reval), columns=reval),
                      cells=[], tests=[], statistics=STATISTICS)
    family, pairs = tested_pairs(algos, comparisons)
    if family != "all pairs":  # absent: all pairs, as in every summary made before the key existed
        out["pairwise_family"] = family
        out["statistics"] = OrderedDict(STATISTICS, holm_family=(
            f"per damage and metric: the tests of the map-level comparisons (more than {ALL_PAIRS_UP_TO} "
            "algorithms)"))
    for d in damages:
        out["cells"] += [c for c in (cell_of(groups, d, a, reval) for a in algos) if c]
        out["tests"] += pairwise_family(groups, d, pairs)
    out["map_level"] = OrderedDict(
        statistics=map_level_statistics(options),
        bootstrap=OrderedDict(draws=options.draws, seed=options.seed, level=options.level),
        metrics=[OrderedDict(m._asdict()) for m in metrics],
        comparisons=[list(c) for c in comparisons],
        maps=sorted({r["map"] for r in rows}),
        per_map=per_map_rows(groups, damages, algos, metrics),
        effects=map_effects(groups, damages, comparisons, metrics, options))
    return out


def summarize_folder(dir_, options=DEFAULT_OPTIONS):
    """(rows, summary, algorithms) of an experiment folder (or an exported one: scripts/export_results.py)."""
    rows, reval = read_runs(os.path.join(dir_, "runs.csv"), with_columns=True)
    algorithms = algorithm_info.Algorithms.of_folder(dir_, {r["algorithm"] for r in rows}, options.safe_ite)
    summary = summarize(rows, reval, algorithms, algorithm_info.experiment_list(dir_, "damages"), options,
                        read_timing(dir_))
    return rows, summary, algorithms


def fmt_q(q, digits):
    if any(math.isnan(v) for v in q):
        return "n/a"
    return f"{q[1]:.{digits}f} [{q[0]:.{digits}f}, {q[2]:.{digits}f}]"


def fmt_p(p):
    if p is None or math.isnan(p):
        return "n/a"
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def fmt_a12(x):
    return "n/a" if math.isnan(x) else f"{x:.2f}"


def fmt_pct(x):
    return "n/a" if x is None or math.isnan(x) else f"{100 * x:.0f}%"


def fmt_value(x, metric, signed=False):
    """A metric's value: a share as a percentage (a difference of shares in points), else digits."""
    if x is None or math.isnan(x):
        return "n/a"
    if metric["kind"] == "share":
        return f"{100 * x:+.0f} pp" if signed else f"{100 * x:.0f}%"
    return f"{x:+.{metric['digits']}f}" if signed else f"{x:.{metric['digits']}f}"


def label_of(summary, a):
    return summary.get("algorithm_titles", {}).get(a, a)


MEDIANS_HEADER = ("best safe speed (m/s), no safe trial as 0", "best safe speed (m/s), runs with a safe trial",
                  "unsafe trials", "runs without a safe trial")


def revalidation_note(summary):
    r = summary["revalidation"]
    if not r["run"]:
        return ("Re-validation of the deployed gaits was not run: runs.csv has no re-validation columns, so best safe "
                "speed is the maximum of noisy measurements over the trials measured safe, and no run is "
                "checked for being recovered.")
    cols = r["columns"]
    parts = [f"re-validated speed: {', '.join('`%s`' % c for c in cols['speeds']) or 'none'}",
             f"share of safe re-runs: {', '.join('`%s`' % c for c in cols['safe_shares']) or 'none'}",
             f"recovered: {'`%s`' % cols['recovered'] if cols['recovered'] else 'none'}"]
    return ("Re-validation of the deployed gaits was run (" + "; ".join(parts) + "): the tables show best safe "
            "speed both as measured in the trials and as re-validated, and the share of runs recovered.")


def medians_markdown(summary, h="##"):
    cols = summary["revalidation"]["columns"]
    head = list(MEDIANS_HEADER)
    head[2:2] = [f"re-validated speed (m/s), `{c}`" for c in cols["speeds"]]
    head += [f"`{c}` (mean)" for c in cols["safe_shares"]]
    head += ["recovered (share of runs)"] if cols["recovered"] else []
    lines = [f"{h} Medians [first quartile, third quartile]", "", revalidation_note(summary), "",
             "| damage | algorithm | runs | " + " | ".join(head) + " |", "|---" * (3 + len(head)) + "|"]
    for c in summary["cells"]:
        v = [fmt_q(c["best_safe_speed_no_safe_as_0"], 3), fmt_q(c["best_safe_speed"], 3)]
        v += [fmt_q(c[col], 3) for col in cols["speeds"]]
        v += [fmt_q(c["unsafe_trials"], 1), str(c["runs_without_safe_trial"])]
        v += [f"{c[col]:.2f}" if not math.isnan(c[col]) else "n/a" for col in cols["safe_shares"]]
        v += [fmt_pct(c[cols["recovered"]])] if cols["recovered"] else []
        lines.append(f"| {c['damage']} | {label_of(summary, c['algorithm'])} | {c['runs']} | " + " | ".join(v) + " |")
    return lines


def map_effects_markdown(summary, h="##"):
    ml = summary["map_level"]
    metrics = {m["key"]: m for m in ml["metrics"]}
    n_maps = len(ml["maps"])
    b = ml["bootstrap"]
    level = f"{100 * b['level']:g}%"
    lines = [f"{h} Map-level effects (the map is the unit of inference)", "",
             f"Per map, the median over its replicates (a share: the mean); the effect is the mean over the "
             f"{n_maps} maps of the per-map difference (first minus second algorithm, runs paired by replicate "
             f"within each map), for speeds also as the ratio of the mean per-map medians. {level} interval: "
             f"hierarchical bootstrap (maps drawn with replacement, then each drawn map's replicate pairs), "
             f"{b['draws']} draws, seed {b['seed']}. p: two-sided sign-flip permutation test over the maps "
             f"(exact); Holm p: corrected over the damages of each comparison and metric. With {n_maps} maps no "
             f"map-level p can go below {min(1.0, 2.0 / 2 ** n_maps):.3g} (2 / 2^{n_maps}), whatever the effect.",
             "", f"| comparison | metric | damage | maps | effect [{level} CI] | ratio [{level} CI] | p | Holm p |",
             "|---" * 8 + "|"]
    for e in ml["effects"]:
        m = metrics[e["metric"]]
        eff = (f"{fmt_value(e['effect'], m, True)} [{fmt_value(e['ci_low'], m, True)}, "
               f"{fmt_value(e['ci_high'], m, True)}]") if not math.isnan(e["effect"]) else "n/a"
        rat = (f"{fmt_pct(e['ratio'])} [{fmt_pct(e['ratio_ci_low'])}, {fmt_pct(e['ratio_ci_high'])}]"
               if m["kind"] == "speed" and not math.isnan(e["ratio"]) else "-")
        lines.append(f"| {label_of(summary, e['a'])} vs {label_of(summary, e['b'])} | {m['short']} | {e['damage']} | "
                     f"{e['maps']} | {eff} | {rat} | {fmt_p(e['p_sign_flip'])} | {fmt_p(e['p_holm_over_damages'])} |")
    return lines


def per_map_markdown(summary, h="##"):
    ml = summary["map_level"]
    maps = ml["maps"]
    lines = [f"{h} Per-map medians", "",
             "Each map's median over its replicates (a share: the mean), and the mean over the maps; "
             "fig_maps.png draws them, one line per map.", ""]
    rows = {(r["damage"], r["algorithm"], r["map"]): r for r in ml["per_map"]}
    for m in ml["metrics"]:
        lines += [f"**{m['label']}**", "",
                  "| damage | algorithm | " + " | ".join(f"map {k}" for k in maps) + " | mean over maps |",
                  "|---" * (3 + len(maps)) + "|"]
        for d in summary["damages"]:
            for a in summary["algorithms"]:
                vals = [rows.get((d, a, k), {}).get(m["key"], math.nan) for k in maps]
                if all(math.isnan(v) for v in vals):
                    continue
                lines.append(f"| {d} | {label_of(summary, a)} | " + " | ".join(fmt_value(v, m) for v in vals)
                             + f" | {fmt_value(mean_or_nan(vals), m)} |")
        lines.append("")
    return lines[:-1]


def family_label(summary):
    """The pairs a Holm family holds; summaries made before pairwise_family existed tested all pairs."""
    if summary.get("pairwise_family", "all pairs") == "all pairs":
        return "all algorithm pairs"
    return (f"the map-level comparisons only: with more than {ALL_PAIRS_UP_TO} algorithms not every pair is "
            "tested")


def pairwise_markdown(summary, h="##"):
    lines = [f"{h} Secondary: pairwise tests on pairs of (map, replicate)", "",
             f"These are {SECONDARY_LABEL}. Two-sided Wilcoxon signed-rank; p: the test's p-value; Holm p: corrected "
             f"within each damage and metric ({family_label(summary)}); A12: Vargha-Delaney P(first > second) + "
             "P(equal)/2 over all runs (0.5: no difference). Best safe speed counts a run without a safe trial as 0.",
             "",
             "| damage | pair | pairs | speed p | speed Holm p | speed A12 | unsafe p | unsafe Holm p | unsafe A12 |",
             "|---" * 9 + "|"]
    for t in summary["tests"]:
        pair = f"{label_of(summary, t['a'])} vs {label_of(summary, t['b'])}"
        cols = [str(t["pairs"])]
        for metric in PAIRED_METRICS:
            cols += [fmt_p(t[f"p_wilcoxon_{metric}"]), fmt_p(t[f"p_holm_{metric}"]), fmt_a12(t[f"a12_{metric}"])]
        lines.append(f"| {t['damage']} | {pair} | " + " | ".join(cols) + " |")
    return lines


def software_line(summary):
    s = summary.get("software") or {}
    fp = summary.get("defaults_fingerprint")
    text = (f"Ran with safe-ite {s.get('version', '?')} (commit {s.get('git_commit', '?')}); algorithm defaults' "
            f"fingerprint {fp}." if fp else
            "The algorithm defaults' fingerprint is not known (timing.json names none: an experiment run before "
            "safe-ite recorded it).")
    reg = summary.get("defaults_fingerprint_of_registry")
    if fp and reg and reg != fp:
        text += (f" **The registry the titles come from has another fingerprint ({reg}): the defaults changed "
                 "between the run and now.**")
    return text


def markdown(summary):
    lines = [software_line(summary), ""] + medians_markdown(summary) + [""] + map_effects_markdown(summary) + [""]
    lines += per_map_markdown(summary) + [""] + pairwise_markdown(summary)
    lines += ["", "summary.json also keeps the unpaired, uncorrected Mann-Whitney U p-values of earlier versions "
              "(`p_best_safe_speed`: runs with a safe trial only; `p_unsafe_trials`), for comparison only."]
    return "\n".join(lines) + "\n"


MANY_TICKS = 8  # beyond this many algorithms the wrapped titles overlap: one line each, upright


def tick_labels(ax, names, summary, shown=True):
    ax.set_xticks(range(len(names)))
    if not shown:
        ax.set_xticklabels([])
    elif len(names) > MANY_TICKS:
        ax.set_xticklabels([label_of(summary, a) for a in names], rotation=90, fontsize=6)
    else:
        ax.set_xticklabels([textwrap.fill(label_of(summary, a), 14) for a in names], rotation=30, fontsize=7,
                           ha="right")


def plot_comparison(rows, summary, path, algorithms=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    algorithms = algorithms or algorithm_info.Algorithms(summary["algorithms"])
    damages, algos = summary["damages"], summary["algorithms"]
    cols = summary["revalidation"]["columns"]
    panels = [("best_safe_speed", "best safe speed,\nmeasured (m/s)")]
    panels += [(c, f"best safe speed,\nre-validated (m/s)\n{c}") for c in cols["speeds"]]
    panels += [("unsafe_trials", "unsafe trials")]
    fig, axes = plt.subplots(len(panels), len(damages), figsize=(3.2 * len(damages) + 0.6, 3.2 * len(panels)),
                             squeeze=False)
    rng = np.random.default_rng(0)  # jitter only, so points do not hide each other
    max_trials = max(r["trials"] for r in rows)
    for j, d in enumerate(damages):
        for row, (key, ylabel) in enumerate(panels):
            ax = axes[row][j]
            for i, a in enumerate(algos):
                runs = [r for r in rows if r["damage"] == d and r["algorithm"] == a]
                vals = np.array([r[key] for r in runs], dtype=float)
                if vals.size == 0:
                    continue
                color = algorithms.color(a)
                # runs without a safe trial: crosses at 0, and the dashed median (re-validated: the
                # column is 0 for them already)
                none = np.array([math.isnan(r["best_safe_speed"]) for r in runs]) if key != "unsafe_trials" \
                    else np.zeros(vals.size, dtype=bool)
                if none.any():
                    x = i + rng.uniform(-0.18, 0.18, size=int(none.sum()))
                    ax.scatter(x, np.zeros(x.size), s=12, marker="x", linewidths=0.7, alpha=0.7, color=color)
                    ax.hlines(np.nanmedian(np.where(none, 0.0, vals)), i - 0.3, i + 0.3, colors="black",
                              linewidth=1.2, linestyles="dashed")
                vals = vals[~none & ~np.isnan(vals)]
                if vals.size == 0:
                    continue
                x = i + rng.uniform(-0.18, 0.18, size=vals.size)
                ax.scatter(x, vals, s=9, alpha=0.55, color=color, edgecolors="none")
                ax.hlines(np.median(vals), i - 0.3, i + 0.3, colors="black", linewidth=2)
            tick_labels(ax, algos, summary)
            ax.grid(axis="y", alpha=0.3)
            if row == 0:
                ax.set_title(f"damage: {d}", fontsize=10)
            if key == "unsafe_trials":
                ax.set_ylim(-0.5, max_trials + 0.5)
            else:
                top = ax.get_ylim()[1]
                ax.set_ylim(-0.03 * top, 1.12 * top)  # 0 m/s in view: no safe trial
            if key in cols["speeds"] and cols["recovered"]:
                for i, a in enumerate(algos):
                    share = mean_or_nan([r[cols["recovered"]] for r in rows
                                         if r["damage"] == d and r["algorithm"] == a])
                    ax.text(i, 1.06 * top, f"{fmt_pct(share)}", ha="center", fontsize=6)
            if j == 0:
                ax.set_ylabel(ylabel, fontsize=8)
    note = ("; re-validated rows: numbers above the points are the share of runs recovered" if cols["recovered"]
            and cols["speeds"] else "")
    title = ("Best safe speed (crosses at 0: runs without a safe trial) and unsafe trials; black lines: medians "
             "(dashed: with the runs without a safe trial counted as 0)" + note)
    fig.suptitle(textwrap.fill(title, 50 * len(damages)), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def plot_maps(summary, path):
    """Per damage (columns) and metric (rows): each map's per-map median for each algorithm, maps as
    lines across the algorithms; the thick black line is the mean over maps."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ml = summary["map_level"]
    damages, algos, maps, metrics = summary["damages"], summary["algorithms"], ml["maps"], ml["metrics"]
    rows = {(r["damage"], r["algorithm"], r["map"]): r for r in ml["per_map"]}
    fig, axes = plt.subplots(len(metrics), len(damages), figsize=(3.2 * len(damages) + 0.6, 2.9 * len(metrics)),
                             squeeze=False)
    cmap = plt.get_cmap("viridis")
    x = np.arange(len(algos))
    for j, d in enumerate(damages):
        for i, m in enumerate(metrics):
            ax = axes[i][j]
            table = np.array([[rows.get((d, a, k), {}).get(m["key"], math.nan) for a in algos] for k in maps])
            for n, k in enumerate(maps):
                ax.plot(x, table[n], marker="o", markersize=3, linewidth=1, alpha=0.8,
                        color=cmap(n / max(1, len(maps) - 1)), label=f"map {k}")
            with warnings.catch_warnings():  # an algorithm without a value on any map: no point
                warnings.simplefilter("ignore", RuntimeWarning)
                ax.plot(x, np.nanmean(table, axis=0), color="black", linewidth=2.2, label="mean over maps")
            tick_labels(ax, algos, summary, shown=len(algos) <= MANY_TICKS or i == len(metrics) - 1)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(f"damage: {d}", fontsize=10)
            if j == 0:
                ax.set_ylabel(textwrap.fill("per-map " + ("mean " if m["aggregate"] == "mean" else "median ")
                                            + m["short"], 24), fontsize=8)
    if len(maps) <= 8:
        axes[0][-1].legend(fontsize=6, loc="best")
    elif len(maps) <= 20:  # a long legend would hide a panel's lines: beside the figure
        axes[0][-1].legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("One line per map: each map's median over its replicates (shares: the mean)", fontsize=9)
    fig.tight_layout()
    # 16 maps x 14 algorithms make a large figure: a lower resolution keeps the committed PNG under 1 MiB
    fig.savefig(path, dpi=130 if len(maps) <= 8 else 80, bbox_inches="tight")
    plt.close(fig)


def plot_curves(curves_file, summary, path, algorithms=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    algorithms = algorithms or algorithm_info.Algorithms(summary["algorithms"])
    data = defaultdict(lambda: defaultdict(list))
    with open_curves(curves_file) as f:
        for row in csv.DictReader(f):
            v = float(row["best_safe_speed"]) if row["best_safe_speed"] != "" else math.nan
            data[(condition(row), row["algorithm"])][int(row["trial"])].append(v)
    damages, algos = summary["damages"], summary["algorithms"]
    fig, axes = plt.subplots(1, len(damages), figsize=(3.2 * len(damages) + 0.6, 3.4), squeeze=False)
    for j, d in enumerate(damages):
        ax = axes[0][j]
        for a in algos:
            per_trial = data.get((d, a))
            if not per_trial:
                continue
            trials = sorted(per_trial)
            # a run with no safe trial yet counts as speed 0 (nothing usable found)
            med = [np.median(np.nan_to_num(per_trial[t], nan=0.0)) for t in trials]
            ax.plot(trials, med, label=label_of(summary, a), color=algorithms.color(a))
        ax.set_title(f"damage: {d}", fontsize=10)
        ax.set_xlabel("trial")
        if j == 0:
            ax.set_ylabel("median best safe speed (m/s)")
        ax.grid(alpha=0.3)
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def curves_path(dir_):
    """DIR/curves.csv, or the exported DIR/curves.csv.gz (committed folders keep it compressed: it
    is the largest table), or None."""
    for name in ("curves.csv", "curves.csv.gz"):
        if os.path.exists(os.path.join(dir_, name)):
            return os.path.join(dir_, name)
    return None


def open_curves(path):
    """A text reader of curves.csv or curves.csv.gz."""
    if path.endswith(".gz"):
        import gzip
        return gzip.open(path, "rt", newline="")
    return open(path, newline="")


def write_figures(dir_, rows, summary, algorithms, out_dir=None, prefix=""):
    """fig_comparison.png, fig_maps.png and (with DIR/curves.csv) fig_curves.png into out_dir (default DIR)."""
    out_dir = out_dir or dir_
    written = []
    for name, draw in (("fig_comparison.png", lambda p: plot_comparison(rows, summary, p, algorithms)),
                       ("fig_maps.png", lambda p: plot_maps(summary, p))):
        draw(os.path.join(out_dir, prefix + name))
        written.append(prefix + name)
    curves = curves_path(dir_)
    if curves:
        plot_curves(curves, summary, os.path.join(out_dir, prefix + "fig_curves.png"), algorithms)
        written.append(prefix + "fig_curves.png")
    return written


def json_safe(x):
    """NaN (no value: no safe trial, no test) as null, so that summary.json is strict JSON."""
    if isinstance(x, float) and math.isnan(x):
        return None
    if isinstance(x, dict):
        return OrderedDict((k, json_safe(v)) for k, v in x.items())
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    return x


def summary_json_text(summary):
    return json.dumps(json_safe(summary), indent=1, allow_nan=False) + "\n"


def add_options(ap):
    """The statistics' options, shared by the scripts that summarise a folder."""
    ap.add_argument("--safe-ite", default=None, help="the safe-ite binary for the algorithms' titles "
                    "(default: PATH, then the build tree; 'none': the names); DIR/algorithms.json wins")
    ap.add_argument("--compare", action="append", default=None, metavar="A:B",
                    help="a map-level comparison, A minus B (repeatable; default: each algorithm against site, "
                         "and site-budget against site-stop-b)")
    ap.add_argument("--bootstrap", type=int, default=map_stats.BOOTSTRAP_DRAWS,
                    help="bootstrap draws (default %(default)s)")
    ap.add_argument("--seed", type=int, default=map_stats.BOOTSTRAP_SEED, help="bootstrap seed (default %(default)s)")
    ap.add_argument("--level", type=float, default=map_stats.BOOTSTRAP_LEVEL,
                    help="confidence level of the intervals (default %(default)s)")


def options_of(args):
    if args.bootstrap < 100:
        fail(f"--bootstrap {args.bootstrap}: expected at least 100 draws")
    if not 0 < args.level < 1:
        fail(f"--level {args.level}: expected a level in (0, 1), e.g. 0.95")
    return Options(args.bootstrap, args.seed, args.level, args.compare, args.safe_ite)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="experiment output folder (holds runs.csv)")
    ap.add_argument("--quiet", action="store_true", help="do not print the table")
    add_options(ap)
    args = ap.parse_args()
    rows, summary, algorithms = summarize_folder(args.dir, options_of(args))
    md = markdown(summary)
    with open(os.path.join(args.dir, "summary.md"), "w") as f:
        f.write(md)
    with open(os.path.join(args.dir, "summary.json"), "w") as f:
        f.write(summary_json_text(summary))
    write_figures(args.dir, rows, summary, algorithms)
    if not args.quiet:
        print(md)
        print(f"figure: {os.path.join(args.dir, 'fig_comparison.png')}")


if __name__ == "__main__":
    main()
