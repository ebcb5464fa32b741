#!/usr/bin/python3
"""Writes the benchmark's pages (docs/benchmark.md's protocol) from exported result folders.

  development page: benchmark_md.py --dev results/benchmark-dev --sensitivity results/sensitivity-* --out PAGE
  held-out page:    benchmark_md.py --heldout results/benchmark --moite-20bw results/benchmark-moite-20bw
                                    --dev results/benchmark-dev --out PAGE

Every number comes from report.py's statistics of the folders (the map is the unit of inference:
map-level effects with a bootstrap interval over maps, then replicates), so that
scripts/results_pages.py can check a committed page against the committed data. The sensitivity
section states, for each of the protocol's conclusions, whether it survives each changed choice.
"""
import argparse
import csv
import math
import os
import sys
from collections import OrderedDict, defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import map_stats  # noqa: E402  (same folder)
import pairwise_stats  # noqa: E402  (same folder)
import report  # noqa: E402  (same folder)
import results_md  # noqa: E402  (same folder)

# The questions of docs/benchmark.md ("The algorithms"), in the page's order.
GROUPS = [
    ("the paper's comparison", ["ite", "moite", "site"]),
    ("ours", ["site-delta", "site-budget", "safeopt"]),
    ("is the map's safety filter alone enough?", ["random-mapsafe", "greedy-mapsafe", "ucb-mapsafe"]),
    ("what does each prior buy?", ["site-flat", "site-speed-prior", "site-safety-prior"]),
    ("what does site-budget add to stopping after B unsafe trials?", ["site-stop-b"]),
    ("what does the map buy at all?", ["cbo"]),
]
SPEED = "best_safe_speed_no_safe_as_0"
REVAL = "reval_speed"
UNSAFE = "unsafe_trials"
RECOVERED = "recovered"
# The conclusions each sensitivity run re-checks: (key, a, b, metric, wording). Each is the map-level
# effect of a minus b; its verdict is "higher", "lower" or "no clear difference" (95% interval).
CONCLUSIONS = [
    ("C1", "site", "ite", UNSAFE, "unsafe trials, sIT&E minus IT&E"),
    ("C2", "site", "ite", SPEED, "best safe speed (measured), sIT&E minus IT&E"),
    ("C3", "site", "ite", RECOVERED, "share of runs recovered, sIT&E minus IT&E"),
    ("C4", "site", "random-mapsafe", SPEED, "best safe speed (measured), sIT&E minus random-mapsafe"),
    ("C5", "site", "random-mapsafe", UNSAFE, "unsafe trials, sIT&E minus random-mapsafe"),
    ("C6", "site-budget", "site", UNSAFE, "unsafe trials, site-budget minus sIT&E"),
    ("C7", "site-budget", "site-stop-b", SPEED, "best safe speed (measured), site-budget minus site-stop-b"),
    ("C8", "site-budget", "site-stop-b", UNSAFE, "unsafe trials, site-budget minus site-stop-b"),
]
BUDGETS = (10, 20, 30)
# The anytime figure's algorithms (all of them are in its table).
CURVE_ALGORITHMS = ["ite", "moite", "site", "site-budget", "site-stop-b", "random-mapsafe", "site-flat", "cbo"]


class Folder:
    """An exported (or live) experiment folder and report.py's summary of it."""

    def __init__(self, dir_, options=report.DEFAULT_OPTIONS):
        self.dir = dir_
        self.name = os.path.basename(os.path.normpath(dir_))
        self.rows, self.summary, self.algorithms = report.summarize_folder(dir_, options)
        self.timing = report.read_timing(dir_) or {}
        self.preset = results_md.preset_name(dir_)
        ml = self.summary["map_level"]
        self.metrics = {m["key"]: m for m in ml["metrics"]}
        self.effects = {(e["damage"], e["a"], e["b"], e["metric"]): e for e in ml["effects"]}
        self.cells = {(c["damage"], c["algorithm"]): c for c in self.summary["cells"]}

    def label(self, a):
        return report.label_of(self.summary, a)

    def effect(self, d, a, b, metric):
        """The map-level effect of a minus b (swapping a report comparison b - a if needed)."""
        e = self.effects.get((d, a, b, metric))
        if e:
            return e["effect"], e["ci_low"], e["ci_high"], e["p_holm_over_damages"]
        e = self.effects.get((d, b, a, metric))
        if e:
            return -e["effect"], -e["ci_high"], -e["ci_low"], e["p_holm_over_damages"]
        return None

    def ratio(self, d, a, b, metric):
        """A speed's ratio of a's mean per-map median to b's, with its interval (None if not compared)."""
        e = self.effects.get((d, a, b, metric))
        if e and not math.isnan(e.get("ratio", math.nan)):
            return e["ratio"], e["ratio_ci_low"], e["ratio_ci_high"]
        e = self.effects.get((d, b, a, metric))
        keys = ("ratio", "ratio_ci_low", "ratio_ci_high")
        if e and not any(math.isnan(e.get(k, math.nan)) or e[k] <= 0 for k in keys):
            return 1 / e["ratio"], 1 / e["ratio_ci_high"], 1 / e["ratio_ci_low"]
        return None

    def holm_floor(self, a, b, metric):
        """The smallest Holm p over damages that any effect of a against b could reach on these maps."""
        floors = [e["p_holm_smallest"] for (d, x, y, m), e in self.effects.items()
                  if m == metric and {x, y} == {a, b} and not math.isnan(e.get("p_holm_smallest", math.nan))]
        return min(floors) if floors else math.nan


def verdict(effect):
    if effect is None or any(math.isnan(x) for x in effect[:3]):
        return "n/a"
    if effect[1] > 0:
        return "higher"
    if effect[2] < 0:
        return "lower"
    return "no clear difference"


def fmt_effect(f, effect, metric):
    if effect is None:
        return "n/a"
    m = f.metrics[metric]
    return (f"{report.fmt_value(effect[0], m, True)} [{report.fmt_value(effect[1], m, True)}, "
            f"{report.fmt_value(effect[2], m, True)}]")


def ratio_vs(f, d, a, b, metric=SPEED):
    """Speed of a as a share of b's: the ratio of mean per-map medians, with its interval."""
    r = f.ratio(d, a, b, metric)
    if not r:
        return "-"
    return f"{report.fmt_pct(r[0])} [{report.fmt_pct(r[1])}, {report.fmt_pct(r[2])}]"


# docs/benchmark.md's decision 1: the four metrics of the headline, each against sIT&E with its interval
# and the sign-flip test over maps, Holm-corrected over the damages.
HEADLINE = [(UNSAFE, "unsafe trials"), (SPEED, "speed (measured)"), (REVAL, "speed (re-validated)"),
            (RECOVERED, "recovered")]


def vs_cell(f, d, a, b, metric):
    """One headline cell: a against b, a speed as the ratio [95% CI], else the difference [95% CI],
    then the Holm p over damages in brackets."""
    e = f.effect(d, a, b, metric)
    if e is None:
        return "n/a"
    shown = ratio_vs(f, d, a, b, metric) if f.metrics[metric]["kind"] == "speed" else "-"
    if shown == "-":
        shown = fmt_effect(f, e, metric)
    return f"{shown} ({report.fmt_p(e[3])})"


def holm_disagreements(f, against, algos, metrics):
    """The verdict rule (95% interval) against the Holm-corrected sign-flip test: the page's lines."""
    clear_not_holm, holm_not_clear, floor = [], [], []
    for metric in metrics:
        for d in f.summary["damages"]:
            for a in algos:
                if a == against or (d, a) not in f.cells:
                    continue
                e = f.effect(d, a, against, metric)
                if e is None or math.isnan(e[3]):
                    continue
                floor.append(f.holm_floor(a, against, metric))
                clear = verdict(e) in ("higher", "lower")
                what = (f"{f.label(a)}, {dict(HEADLINE).get(metric, metric)}, "
                        f"damage {results_md.DAMAGE_NUMBER.get(d, d)}")
                if clear and e[3] >= 0.05:
                    clear_not_holm.append(f"{what} ({report.fmt_p(e[3])})")
                elif not clear and e[3] < 0.05:
                    holm_not_clear.append(f"{what} ({report.fmt_p(e[3])})")
    if floor and min(floor) >= 0.05:
        return [f"With {len(f.summary['map_level']['maps'])} maps no Holm p over the damages can go below "
                f"{report.fmt_p(min(floor))}: no per-damage difference here survives the correction, whatever "
                f"its interval."]
    return ["The verdicts of this page's tables follow docs/benchmark.md's decision 1 (the 95% interval); a "
            "claim of a clear per-damage difference in the README and the discussion also needs a Holm p below "
            "0.05. Where the two disagree against sIT&E:", "",
            "- interval away from 0 but Holm p of 0.05 or more, so not claimed as a clear difference: "
            + ("; ".join(clear_not_holm) or "none"),
            "- Holm p below 0.05 but the interval holds 0: " + ("; ".join(holm_not_clear) or "none")]


def provenance(f, what):
    t = f.timing
    s = t.get("software", {})
    n_maps = len(f.summary["map_level"]["maps"])
    runs = len(f.rows)
    reps = sorted({r["replicate"] for r in f.rows})
    return [f"- {what}: `{f.dir_rel}` ({runs} runs: {len(f.summary['damages'])} damages x "
            f"{len(f.summary['algorithms'])} algorithms x {n_maps} maps x {len(reps)} replicates; config "
            f"`{f.preset}`)",
            f"- binary: safe-ite {s.get('version', '?')}, commit {s.get('git_commit', '?')}; algorithm defaults' "
            f"fingerprint {f.summary.get('defaults_fingerprint') or '?'}",
            f"- machine: `{machine_of(t)}`, {t.get('threads', '?')} threads; per-run wall time: median "
            f"{percentile([float(r['wall_time_s']) for r in f.rows if r.get('wall_time_s')], 50):.1f} s, sum "
            f"{sum(float(r['wall_time_s']) for r in f.rows if r.get('wall_time_s')) / 60:.0f} min; the last "
            f"`safe-ite experiment` session: adaptation {t.get('adaptation_time_s', math.nan) / 60:.1f} min wall "
            f"for {t.get('runs_run', '?')} runs ({t.get('runs_skipped', 0)} skipped as done), maps "
            f"{t.get('map_time_s', math.nan) / 60:.1f} min"]


def machine_of(timing):
    m = timing.get("machine", "?")
    return f"{m.get('uname', '?')}, nproc {m.get('nproc', '?')}" if isinstance(m, dict) else m


def percentile(x, q):
    if not x:
        return math.nan
    x = sorted(x)
    k = (len(x) - 1) * q / 100.0
    lo, hi = int(math.floor(k)), int(math.ceil(k))
    return x[lo] + (x[hi] - x[lo]) * (k - lo)


def algorithms_table(f, h):
    """Every algorithm per damage: medians, recovered share, and the map-level effect against sIT&E on
    docs/benchmark.md's four headline metrics, each with its interval and Holm p."""
    lines = [f"{h} Every algorithm against sIT&E", "",
             "Medians over all runs of a damage and algorithm (a run without a safe trial counts as speed 0); "
             "recovered: the share of runs whose deployed gait was safe again on re-test (docs/adaptation.md, "
             "\"Re-validation\"). Against sIT&E, on docs/benchmark.md's four headline metrics (decision 1): the "
             "map-level effect (mean over maps of the per-map difference of medians; recovered: of shares) with "
             "its 95% hierarchical-bootstrap interval, a speed shown as the ratio of the mean per-map medians "
             "with that ratio's interval; in brackets the Holm p: sign-flip test over maps, corrected over the "
             "four damages.", ""]
    head = ["question", "algorithm", "unsafe trials", "speed m/s (measured)", "speed m/s (re-validated)",
            "recovered"] + [f"{words} vs sIT&E [95% CI] (Holm p)" for _, words in HEADLINE]
    for d in f.summary["damages"]:
        lines += [f"**{results_md.DAMAGE_NUMBER.get(d, '?')}: {d}**", "", "| " + " | ".join(head) + " |",
                  "|---" * len(head) + "|"]
        for question, algos in GROUPS:
            for a in algos:
                c = f.cells.get((d, a))
                if not c:
                    continue
                if a == "site":
                    vs = ["(reference)"] * len(HEADLINE)
                else:
                    vs = [vs_cell(f, d, a, "site", m) for m, _ in HEADLINE]
                lines.append(f"| {question} | {f.label(a)} | {c[UNSAFE][1]:.1f} | {c[SPEED][1]:.3f} | "
                             f"{results_md.fmt(c.get(REVAL, [math.nan] * 3)[1], 3)} | "
                             f"{report.fmt_pct(c.get(RECOVERED, math.nan))} | " + " | ".join(vs) + " |")
        lines.append("")
    algos = [a for _, group in GROUPS for a in group]
    return lines + holm_disagreements(f, "site", algos, [m for m, _ in HEADLINE])


def stop_b_table(f, h):
    """site-budget against its baseline, per damage and metric."""
    if not all((f.summary["damages"][0], a) in f.cells for a in ("site-budget", "site-stop-b")):
        return []
    lines = [f"{h} site-budget against site-stop-b", "",
             "site-stop-b is sIT&E until B = 2 unsafe trials, then the safest untried cell: what site-budget "
             "must beat. Effect: site-budget minus site-stop-b, map level, 95% interval; in brackets the Holm p "
             "(sign-flip test over maps, corrected over the four damages).", "",
             "| damage | speed (measured) | speed (re-validated) | unsafe trials | recovered | speed ratio |",
             "|---" * 6 + "|"]
    for d in f.summary["damages"]:
        metrics = (SPEED, REVAL, UNSAFE, RECOVERED)
        cols = []
        for m in metrics:
            e = f.effect(d, "site-budget", "site-stop-b", m)
            cols.append(f"{fmt_effect(f, e, m)} ({report.fmt_p(e[3])})" if e else "n/a")
        lines.append(f"| {d} | " + " | ".join(cols) + f" | {ratio_vs(f, d, 'site-budget', 'site-stop-b')} |")
    beats, wins, losses = stop_b_decision(f)
    lines += ["", "docs/benchmark.md's decision 2 (fixed before the held-out run): site-budget beats site-stop-b "
              "if, on some damage, it is clearly better in re-validated speed, share recovered or unsafe trials, "
              "and on no damage clearly worse in one of them. Here: **site-budget "
              + ("beats" if beats else "does not beat") + " site-stop-b** (clearly better: "
              + ("; ".join(wins) or "nowhere") + "; clearly worse: " + ("; ".join(losses) or "nowhere") + ")."]
    return lines


def stop_b_decision(f):
    """docs/benchmark.md's decision 2, fixed before the held-out run: (beats, wins, losses). site-budget
    beats site-stop-b if on some damage site-budget minus site-stop-b is higher for re-validated speed
    or the share recovered, or lower for unsafe trials (95% interval), and on no damage the reverse."""
    good = {REVAL: "higher", RECOVERED: "higher", UNSAFE: "lower"}
    bad = {REVAL: "lower", RECOVERED: "lower", UNSAFE: "higher"}
    wins, losses = [], []
    for d in f.summary["damages"]:
        for m in (REVAL, RECOVERED, UNSAFE):
            v = verdict(f.effect(d, "site-budget", "site-stop-b", m))
            if v == good[m]:
                wins.append(f"{d}: {f.metrics[m]['short']} {v}")
            elif v == bad[m]:
                losses.append(f"{d}: {f.metrics[m]['short']} {v}")
    return bool(wins) and not losses, wins, losses


def read_curves(dir_):
    """{(damage, algorithm): {trial: [best safe speed of each run, no safe trial as 0]}}."""
    data = defaultdict(lambda: defaultdict(list))
    for (d, a, t), runs in keyed_curves(dir_).items():
        data[(d, a)][t] = [runs[k] for k in sorted(runs)]
    return data


def keyed_curves(dir_):
    """{(damage, algorithm, trial): {(map, replicate): best safe speed, no safe trial yet as 0}}."""
    path = report.curves_path(dir_)
    out = defaultdict(dict)
    if not path:
        return out
    with report.open_curves(path) as fh:
        for row in csv.DictReader(fh):
            v = float(row["best_safe_speed"]) if row["best_safe_speed"] != "" else 0.0
            out[(row["damage"], row["algorithm"], int(row["trial"]))][(int(row["map"]), int(row["replicate"]))] = v
    return out


def curve_effect(curves, d, a, b, trial, options=report.DEFAULT_OPTIONS):
    """The map-level effect of a minus b on best safe speed after `trial` trials, as Folder.effect gives it,
    but with the sign-flip test's uncorrected p last (budget_conclusions corrects it over the damages)."""
    va, vb = curves.get((d, a, trial)), curves.get((d, b, trial))
    if not va or not vb:
        return None
    groups = {}
    for k in sorted(set(va) & set(vb)):
        groups.setdefault(k[0], ([], []))
        groups[k[0]][0].append(va[k])
        groups[k[0]][1].append(vb[k])
    groups = {m: (map_stats.np.array(x), map_stats.np.array(y)) for m, (x, y) in groups.items()}
    rng = map_stats.rng_for(options.seed, d, a, b, SPEED, trial)
    e = map_stats.compare(groups, "median", options.draws, options.level, rng)
    return e["effect"], e["ci_low"], e["ci_high"], e["p_sign_flip"]


def holm_over_damages(effects):
    """effects: [effect or None] of one comparison, one per damage; the same with the p made Holm's."""
    have = [i for i, e in enumerate(effects) if e is not None and not math.isnan(e[3])]
    out = list(effects)
    for i, p in zip(have, pairwise_stats.holm([effects[i][3] for i in have])):
        out[i] = effects[i][:3] + (p,)
    return out


def budget_conclusions(f, h):
    """The speed conclusions after 10, 20 and 30 trials (from the anytime curves)."""
    curves = keyed_curves(f.dir)
    if not curves:
        return []
    lines = [f"{h} Trial budget: do the speed conclusions hold after 10 and 20 trials?", "",
             "The speed conclusions of the sensitivity section, judged the same way on the best safe speed "
             "after 10, 20 and 30 trials of the same runs (curves.csv); in brackets the sign-flip test's p over "
             "maps, Holm-corrected over the damages of each conclusion and budget.",
             "", f"**This check covers speed only** ({', '.join(k for k, _, _, m, _ in CONCLUSIONS if m == SPEED)}): "
             "curves.csv holds each run's best safe speed after each trial but no per-trial unsafe counts, so "
             "the unsafe-trial and recovered conclusions ("
             + ", ".join(k for k, _, _, m, _ in CONCLUSIONS if m != SPEED) + ") are judged after 30 trials only.",
             "", "| conclusion | damage | " + " | ".join(f"after {b} trials" for b in BUDGETS) + " |",
             "|---" * (2 + len(BUDGETS)) + "|"]
    kept = defaultdict(lambda: [0, 0])
    for key, a, b, metric, words in CONCLUSIONS:
        if metric != SPEED:
            continue
        damages = f.summary["damages"]
        by_budget = [holm_over_damages([curve_effect(curves, d, a, b, t) for d in damages]) for t in BUDGETS]
        for j, d in enumerate(damages):
            effects = [by_budget[i][j] for i in range(len(BUDGETS))]
            final = verdict(effects[-1])
            cells = []
            for t, e in zip(BUDGETS, effects):
                v = verdict(e)
                p = f" ({report.fmt_p(e[3])})" if e else ""
                cells.append(f"{fmt_effect(f, e, metric)} {v_short(v)}{p}" + ("" if v == final else " (differs)"))
                if t != BUDGETS[-1]:
                    kept[key][1] += 1
                    kept[key][0] += v == final
            lines.append(f"| {key}: {words} | {d} | " + " | ".join(cells) + " |")
    lines += [""] + [f"- {k}: the 30-trial verdict already holds in {n} of {t} (budget, damage) pairs"
                     for k, (n, t) in kept.items()]
    return lines


def budget_table(f, h):
    """Median best safe speed after 10, 20 and 30 trials [quartiles over runs]."""
    curves = read_curves(f.dir)
    if not curves:
        return []
    lines = [f"{h} Trial budget: 10, 20 and 30 trials", "",
             "The anytime curves of the 30-trial runs: best safe speed (m/s, no safe trial yet as 0) after 10, 20 "
             "and 30 trials, median [first, third quartile] over the runs. fig_budget.png draws the medians with "
             "the interquartile band.", "",
             "| damage | algorithm | " + " | ".join(f"after {b} trials" for b in BUDGETS) + " |",
             "|---" * (2 + len(BUDGETS)) + "|"]
    for d in f.summary["damages"]:
        for _, algos in GROUPS:
            for a in algos:
                per = curves.get((d, a))
                if not per:
                    continue
                cols = []
                for b in BUDGETS:
                    x = per.get(b, [])
                    cols.append(report.fmt_q([percentile(x, 25), percentile(x, 50), percentile(x, 75)], 3)
                                if x else "n/a")
                lines.append(f"| {d} | {f.label(a)} | " + " | ".join(cols) + " |")
    return lines


def plot_budget(f, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    curves = read_curves(f.dir)
    damages = f.summary["damages"]
    fig, axes = plt.subplots(1, len(damages), figsize=(3.3 * len(damages) + 0.6, 3.5), squeeze=False)
    for j, d in enumerate(damages):
        ax = axes[0][j]
        for a in CURVE_ALGORITHMS:
            per = curves.get((d, a))
            if not per:
                continue
            ts = sorted(per)
            med = [percentile(per[t], 50) for t in ts]
            line, = ax.plot(ts, med, label=f.label(a), lw=1.3)
            ax.fill_between(ts, [percentile(per[t], 25) for t in ts], [percentile(per[t], 75) for t in ts],
                            color=line.get_color(), alpha=0.15, lw=0)
        for b in BUDGETS:
            ax.axvline(b, color="0.8", lw=0.6, zorder=0)
        ax.set_title(d, fontsize=8)
        ax.set_xlabel("trial")
        if j == 0:
            ax.set_ylabel("best safe speed (m/s)")
    axes[0][-1].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def changed_choice(f):
    """What a sensitivity config changes, from its resolved config's first comment lines."""
    name = f.name[len("sensitivity-"):] if f.name.startswith("sensitivity-") else f.name
    labels = {"threshold-p30": "threshold: 30th percentile", "threshold-p70": "threshold: 70th percentile",
              "constraint-scale-0.1": "constraint scale 0.1 BW", "constraint-scale-1": "constraint scale 1 BW",
              "length-scale-0.05": "length-scale 0.05", "length-scale-0.2": "length-scale 0.2"}
    return labels.get(name, name)


def sensitivity_section(dev, sens, h):
    lines = [f"{h} Sensitivity: which conclusions survive each change", "",
             "Each conclusion is a map-level effect (first algorithm minus second) on the development maps, "
             "judged by its 95% interval: **higher**, **lower** or no clear difference (the interval holds 0). "
             "The default column is the development run (threshold: each map's median, constraint scale 0.25 "
             "BW, length-scale 0.1); each other column changes one of them (experiments/sensitivity/). A "
             "conclusion survives a change when its verdict is the default's; with 4 maps, an interval that "
             "touches 0 is weak evidence either way.", ""]
    cols = [("default", dev)] + [(changed_choice(s), s) for s in sens]
    lines += ["| conclusion | damage | " + " | ".join(c for c, _ in cols) + " |", "|---" * (2 + len(cols)) + "|"]
    survive = OrderedDict()
    for key, a, b, metric, words in CONCLUSIONS:
        for d in dev.summary["damages"]:
            base = verdict(dev.effect(d, a, b, metric))
            cells = []
            for name, f in cols:
                e = f.effect(d, a, b, metric)
                v = verdict(e)
                mark = "" if name == "default" or v == base else " (changed)"
                cells.append(f"{fmt_effect(f, e, metric)} {v_short(v)}{mark}")
                if name != "default":
                    survive.setdefault(key, [0, 0])
                    survive[key][1] += 1
                    survive[key][0] += v == base
            lines.append(f"| {key}: {words} | {d} | " + " | ".join(cells) + " |")
    lines += ["", "Survival: how many of the (change, damage) pairs keep the default's verdict.", ""]
    for key, a, b, metric, words in CONCLUSIONS:
        kept, total = survive.get(key, [0, 0])
        lines.append(f"- {key} ({words}): {kept} of {total}")
    return lines


def replication_section(dev, held, h):
    """The conclusions on the development maps against the same conclusions on the held-out maps."""
    lines = [f"{h} Did the development maps' conclusions hold on the held-out maps?", "",
             "The conclusions of docs/results-development.md's sensitivity section, judged the same way (95% "
             "interval of the map-level effect) on the 4 development maps and on the held-out maps.", "",
             "| conclusion | damage | development maps | held-out maps |", "|---|---|---|---|"]
    held_same = 0
    total = 0
    for key, a, b, metric, words in CONCLUSIONS:
        for d in held.summary["damages"]:
            ed, eh = dev.effect(d, a, b, metric), held.effect(d, a, b, metric)
            vd, vh = verdict(ed), verdict(eh)
            total += 1
            held_same += vd == vh
            mark = "" if vd == vh else " (differs)"
            lines.append(f"| {key}: {words} | {d} | {fmt_effect(dev, ed, metric)} {v_short(vd)} | "
                         f"{fmt_effect(held, eh, metric)} {v_short(vh)}{mark} |")
    lines += ["", f"The same verdict on {held_same} of {total} (conclusion, damage) pairs."]
    return lines


def reference_section(held, ref, h):
    """MO-IT&E at the map's highest safety value (the main run) and at the paper's 20 BW."""
    lines = [f"{h} MO-IT&E at both EHVI reference points", "",
             "The main run puts EHVI's reference point at each map's highest safety value (`map_max`, our "
             "choice); experiments/benchmark-moite-20bw.yaml runs MO-IT&E at the paper's 20 BW on the same maps "
             "and seeds (its sIT&E runs are the main run's again, so each folder pairs MO-IT&E with sIT&E). "
             "Medians over the runs; against sIT&E on the four headline metrics: map-level effect [95% CI] "
             "(Holm p over the damages), as in the first table.", "",
             "| damage | reference | unsafe trials | speed m/s (measured) | speed m/s (re-validated) | recovered | "
             + " | ".join(f"{words} vs sIT&E" for _, words in HEADLINE) + " |", "|---" * (6 + len(HEADLINE)) + "|"]
    for d in held.summary["damages"]:
        for name, f in (("map_max (main run)", held), ("20 BW (the paper's)", ref)):
            c = f.cells.get((d, "moite"))
            if not c:
                continue
            lines.append(f"| {d} | {name} | {c[UNSAFE][1]:.1f} | {c[SPEED][1]:.3f} | "
                         f"{results_md.fmt(c.get(REVAL, [math.nan] * 3)[1], 3)} | "
                         f"{report.fmt_pct(c.get(RECOVERED, math.nan))} | "
                         + " | ".join(vs_cell(f, d, "moite", "site", m) for m, _ in HEADLINE) + " |")
    return lines


def per_map_sections(f, stem, out_dir, draw, h):
    """Per-map medians of every algorithm (folded: 16 maps make a wide table), their figure with one
    line per map, and the secondary pairwise tests over (map, replicate) pairs."""
    fig = f"{stem}_fig_maps.png"
    if draw:
        report.plot_maps(f.summary, os.path.join(out_dir, fig))
    per_map = report.per_map_markdown(f.summary, h)
    pairs = report.pairwise_markdown(f.summary, h)
    return (per_map[:4] + [f"![{fig}]({fig})", "", "<details><summary>The per-map table</summary>", ""]
            + per_map[4:] + ["", "</details>", ""] + pairs[:4]
            + ["<details><summary>The pairwise table</summary>", ""] + pairs[4:] + ["", "</details>"])


def v_short(v):
    return {"higher": "**higher**", "lower": "**lower**", "no clear difference": "(no clear difference)"}.get(v, v)


def page(args):
    rel = args.root or os.path.dirname(HERE)
    dev = Folder(args.dev) if args.dev else None
    sens = [Folder(s) for s in args.sensitivity]
    held = Folder(args.heldout) if args.heldout else None
    ref = Folder(args.moite_20bw) if getattr(args, "moite_20bw", "") else None
    for f in [x for x in [dev, held, ref] if x] + sens:
        f.dir_rel = os.path.relpath(f.dir, rel)
    stem = os.path.splitext(os.path.basename(args.out))[0]
    L = []
    if held:
        L += ["# Benchmark: held-out maps", "", "<!-- Generated by scripts/benchmark_md.py from committed data; "
              "do not edit by hand. -->", "",
              "The headline of docs/benchmark.md's protocol: 16 map seeds nobody looked at, run once with the "
              "frozen defaults (docs/benchmark.md, \"Frozen before the held-out run\").", "", "## Provenance", ""]
        L += provenance(held, "held-out run")
        if ref:
            L += provenance(ref, "MO-IT&E at 20 BW")[:1]
        L += [""]
        L += algorithms_table(held, "##") + [""] + stop_b_table(held, "##") + [""]
        if ref:
            L += reference_section(held, ref, "##") + [""]
        if dev:
            L += replication_section(dev, held, "##") + [""]
        L += budget_table(held, "##") + [""] + budget_conclusions(held, "##") + [""]
        L += [f"![{stem}_fig_budget.png]({stem}_fig_budget.png)", ""]
        L += per_map_sections(held, stem, os.path.dirname(args.out), args.figures, "##") + [""]
        if args.figures:
            plot_budget(held, os.path.join(os.path.dirname(args.out), f"{stem}_fig_budget.png"))
    else:
        L += ["# Development results: the benchmark's development maps and the sensitivity runs", "",
              "<!-- Generated by scripts/benchmark_md.py from committed data; do not edit by hand. -->", "",
              "**These are development results.** Maps 1-4 are the maps every design choice so far looked at "
              "(docs/benchmark.md); the numbers here chose and froze the defaults and are not evidence for "
              "them. The held-out run is the headline.", "", "## Provenance", ""]
        L += provenance(dev, "development run") + [""]
        for s in sens:
            L += provenance(s, f"sensitivity ({changed_choice(s)})")[:1]
        L += [""] + algorithms_table(dev, "##") + [""] + stop_b_table(dev, "##") + [""]
        L += budget_table(dev, "##") + ["", f"![{stem}_fig_budget.png]({stem}_fig_budget.png)", ""]
        L += budget_conclusions(dev, "##") + [""]
        if sens:
            L += sensitivity_section(dev, sens, "##") + [""]
        L += per_map_sections(dev, stem, os.path.dirname(args.out), args.figures, "##") + [""]
        if args.figures:
            plot_budget(dev, os.path.join(os.path.dirname(args.out), f"{stem}_fig_budget.png"))
    if args.discussion and os.path.exists(args.discussion):
        with open(args.discussion) as fh:
            L += ["## Discussion", "", fh.read().strip(), ""]
    return "\n".join(L).rstrip() + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dev", default="", help="the development run's folder (results/benchmark-dev)")
    ap.add_argument("--sensitivity", nargs="*", default=[], help="sensitivity folders (results/sensitivity-*)")
    ap.add_argument("--heldout", default="", help="the held-out run's folder (results/benchmark)")
    ap.add_argument("--moite-20bw", default="", help="MO-IT&E at the paper's reference on the held-out maps "
                    "(results/benchmark-moite-20bw)")
    ap.add_argument("--out", required=True, help="the page (its figures go beside it)")
    ap.add_argument("--discussion", default="", help="people-written text appended to the page")
    ap.add_argument("--root", default="", help="paths on the page are relative to this (default: the source tree)")
    ap.add_argument("--no-figures", dest="figures", action="store_false")
    args = ap.parse_args()
    if not args.dev and not args.heldout:
        ap.error("give --dev or --heldout")
    text = page(args)
    with open(args.out, "w") as fh:
        fh.write(text)
    print(f"benchmark_md: wrote {args.out}")


if __name__ == "__main__":
    main()
