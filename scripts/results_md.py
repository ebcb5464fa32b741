#!/usr/bin/python3
"""Writes docs/results.md from `safe-ite experiment` output folders (never by hand).

Reads each DIR's runs.csv, experiment.yaml and timing.json through report.py (so the page has the
report's statistics: the map-level effects first, the per-map medians, the pairs tests as a
secondary table), draws the figures beside the page, and puts the measured medians beside the
paper's (Papaspyros et al. 2016), with the machine, the wall time, the git commit of the binary
and the algorithm defaults' fingerprint, and marks the issue's targets met / not met. A discussion
of the differences is taken from a short text file (default: experiments/discussion.md of the
source tree) if it exists.

DIR is an experiment folder or an exported one (results/<preset>/, scripts/export_results.py);
the page depends only on what an exported folder holds (no clock, no checkout state), so that
scripts/results_pages.py can check a committed page against the committed data.

Usage: results_md.py DIR [DIR ...] [--out docs/results.md] [--discussion FILE] [--transfer TDIR] [--commit SHA]
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import report  # noqa: E402  (same folder)

SOURCE = os.path.dirname(HERE)

# The paper's reported medians (section 4, Fig. 2): unsafe trials out of 30.
PAPER_UNSAFE = {
    "ite": {"all": "about 29"},
    "moite": {"all": "above 22"},
    "site": {"locked_shoulder": "below 10", "locked_hip": "below 10", "locked_shoulder_angled_elbow": "14",
             "combined": "below 10"},
    "site-delta": {"all": "(not in the paper)"},
}
PAPER_SPEED = {
    "ite": "lower than sIT&E's",
    "moite": "lower than sIT&E's",
    "site": "highest (p < 0.001 except damage 3)",
    "site-delta": "(not in the paper)",
}
DAMAGE_NUMBER = {d: i + 1 for i, d in enumerate(report.DAMAGE_ORDER)}


def preset_name(dir_):
    path = os.path.join(dir_, "experiment.yaml")
    if not os.path.exists(path):
        return "unknown"
    with open(path) as f:
        first = f.readline().strip()
    prefix = "# Resolved by safe-ite experiment from "
    return os.path.basename(first[len(prefix):]) if first.startswith(prefix) else "unknown"


def fmt(x, digits):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def cell_of(summary, damage, algo):
    for c in summary["cells"]:
        if c["damage"] == damage and c["algorithm"] == algo:
            return c
    return None


def test_of(summary, damage, a, b):
    for t in summary["tests"]:
        if t["damage"] == damage and {t["a"], t["b"]} == {a, b}:
            return t
    return None


def a12_of(test, algo, metric):
    """A12 of `algo` over the other algorithm of `test` (the test's A12 is its first over its second)."""
    if test is None:
        return math.nan
    a12 = test[f"a12_{metric}"]
    return a12 if test["a"] == algo else 1.0 - a12


def targets(summary, trials, budget=math.nan):
    """The issues' targets per damage: list of (name, damage, met: bool|None, detail). `budget`: the
    preset's site-budget B (adapt.budget), whose target is median unsafe trials <= B + 1."""
    scale = trials / 30.0
    site_max = 6 * scale
    delta_max = 2 * scale
    scaled_site = f" (scaled: {site_max:.3g} of {trials})" if trials != 30 else ""
    scaled_delta = f" (scaled: {delta_max:.3g} of {trials})" if trials != 30 else ""
    out = []
    for d in summary["damages"]:
        site, ite, delta = cell_of(summary, d, "site"), cell_of(summary, d, "ite"), cell_of(summary, d, "site-delta")
        if site:
            u = site["unsafe_trials"][1]
            out.append(("sIT&E median unsafe trials <= 6 of 30" + scaled_site, d, u <= site_max,
                        f"median {fmt(u, 1)}"))
        if site and ite:
            t = test_of(summary, d, "ite", "site")
            s_site, s_ite = site["best_safe_speed"][1], ite["best_safe_speed"][1]
            z_site, z_ite = site["best_safe_speed_no_safe_as_0"][1], ite["best_safe_speed_no_safe_as_0"][1]
            p = t["p_holm_best_safe_speed_no_safe_as_0"] if t else math.nan
            a12 = a12_of(t, "site", "best_safe_speed_no_safe_as_0")
            # The test counts runs without a safe trial as speed 0 (nothing usable): leaving them out
            # flatters the algorithm that fails most often. The medians must agree both ways.
            met = ((not math.isnan(s_site)) and (math.isnan(s_ite) or s_site > s_ite) and z_site > z_ite
                   and p < 0.001)
            out.append(("sIT&E best safe speed above IT&E's, Holm p < 0.001", d, met,
                        f"median {fmt(z_site, 3)} vs {fmt(z_ite, 3)} m/s (no safe trial as 0), "
                        f"Holm p = {report.fmt_p(p)}, A12 = {report.fmt_a12(a12)}; "
                        f"runs with a safe trial: {fmt(s_site, 3)} vs {fmt(s_ite, 3)}"))
        if delta:
            u = delta["unsafe_trials"][1]
            out.append(("site-delta median unsafe trials <= 2 of 30" + scaled_delta, d, u <= delta_max,
                        f"median {fmt(u, 1)}"))
        if delta and site:
            s_delta, s_site = delta["best_safe_speed"][1], site["best_safe_speed"][1]
            ok = not math.isnan(s_delta) and not math.isnan(s_site) and s_delta >= 0.95 * s_site
            ratio = s_delta / s_site if not math.isnan(s_delta) and not math.isnan(s_site) and s_site > 0 else math.nan
            out.append(("site-delta best safe speed >= 95% of sIT&E's", d, ok,
                        f"median {fmt(s_delta, 3)} vs {fmt(s_site, 3)} m/s ({fmt(100 * ratio, 0)}%)"))
        budget_cell = cell_of(summary, d, "site-budget")
        if budget_cell and site and not math.isnan(budget):
            u = budget_cell["unsafe_trials"][1]
            out.append((f"site-budget median unsafe trials <= B + 1 = {budget + 1:g}", d, u <= budget + 1,
                        f"median {fmt(u, 1)}"))
            s_b, s_site = budget_cell["best_safe_speed"][1], site["best_safe_speed"][1]
            ok = not math.isnan(s_b) and not math.isnan(s_site) and s_b >= 0.95 * s_site
            ratio = s_b / s_site if not math.isnan(s_b) and not math.isnan(s_site) and s_site > 0 else math.nan
            out.append(("site-budget best safe speed >= 95% of sIT&E's", d, ok,
                        f"median {fmt(s_b, 3)} vs {fmt(s_site, 3)} m/s ({fmt(100 * ratio, 0)}%)"))
    return out


def small_sample_note(summary):
    """Why p < 0.001 cannot be reached with few pairs: the exact signed-rank test's smallest p, times
    Holm's factor for the smallest p of a family."""
    pairs = min((t["pairs"] for t in summary["tests"]), default=0)
    family = len(summary["algorithms"]) * (len(summary["algorithms"]) - 1) // 2
    if pairs == 0 or pairs > 30:
        return ""
    p_min = min(1.0, family * 2.0 / 2 ** pairs)
    if p_min < 0.001:
        return ""
    return (f" With {pairs} pairs per comparison the exact two-sided Wilcoxon signed-rank test's smallest p "
            f"is {2.0 / 2 ** pairs:.3g}, {p_min:.3g} after Holm's correction over {family} pairs, so the "
            "p < 0.001 targets cannot be met at this size.")


def read_yaml(dir_):
    """The experiment's resolved config (DIR/experiment.yaml), {} if absent."""
    path = os.path.join(dir_, "experiment.yaml")
    if not os.path.exists(path):
        return {}
    import yaml  # python3-yaml, a dependency of the report scripts
    with open(path) as f:
        return yaml.safe_load(f) or {}


class Preset:
    """One experiment folder: its runs, summary, timing and resolved config."""

    def __init__(self, dir_, options=report.DEFAULT_OPTIONS):
        self.dir = dir_
        self.rows, self.summary, self.algorithms = report.summarize_folder(dir_, options)
        self.trials = max(r["trials"] for r in self.rows)
        self.name = preset_name(dir_)
        self.stem = os.path.splitext(self.name)[0]
        self.config = read_yaml(dir_)
        self.timing = report.read_timing(dir_)

    def budget(self):
        return float((self.config.get("adapt") or {}).get("budget", math.nan))

    def label(self, a):
        return self.algorithms.label(a)


def display_path(path, root=SOURCE):
    """A path as the page shows it: relative to the source tree when inside it (the same page from
    any checkout), else as given."""
    full = os.path.abspath(path)
    root = os.path.abspath(root)
    return os.path.relpath(full, root) if full == root or full.startswith(root + os.sep) else path


def provenance(p, commit, root=SOURCE):
    L = [f"- data: `{display_path(p.dir, root)}` (runs.csv, experiment.yaml, timing.json)"]
    software = p.timing.get("software", {})
    if commit:
        L.append(f"- git commit of the binary that ran the experiment: {commit} (given with --commit)")
    elif software.get("git_commit"):
        L.append(f"- git commit of the binary that ran the experiment: {software['git_commit']} "
                 f"(safe-ite {software.get('version', '?')})")
    else:
        L.append("- git commit of the binary that ran the experiment: unknown (timing.json names none)")
    fp = software.get("defaults_fingerprint")
    L.append(f"- algorithm defaults' fingerprint (`safe-ite algorithms --json`): {fp}" if fp else
             "- algorithm defaults' fingerprint: not recorded (an experiment run before safe-ite recorded it)")
    m = p.timing.get("machine", {})
    L.append(f"- machine: `{m.get('uname', '?')}`, nproc {m.get('nproc', '?')}, {m.get('threads', '?')} threads used")
    t = p.timing
    if t:
        L.append(f"- wall time of the last `safe-ite experiment` session: maps {t['map_time_s']:.0f} s "
                 f"({', '.join(x['action'] for x in t['maps'])}), adaptation {t['adaptation_time_s']:.0f} s "
                 f"for {t['runs_run']} runs ({t['runs_skipped']} skipped as already finished)")
    wall = [float(r["wall_time_s"]) for r in p.rows if r.get("wall_time_s", "") != ""]
    if wall:
        L.append(f"- per-run wall time (from runs.csv): median {sorted(wall)[len(wall) // 2]:.1f} s, "
                 f"sum {sum(wall):.0f} s")
    return L


def measured_table(p):
    cols = p.summary["revalidation"]["columns"]
    extra = [f"best safe speed m/s, re-validated (`{c}`)" for c in cols["speeds"]]
    extra += ["runs recovered"] if cols["recovered"] else []
    L = ["Medians [first quartile, third quartile]; the paper's figures are for 30 trials"
         + (f", ours for {p.trials} (scale by {p.trials}/30 to compare)." if p.trials != 30 else "."), "",
         report.revalidation_note(p.summary), "",
         "| damage | algorithm | unsafe trials (measured) | unsafe trials (paper) | "
         "best safe speed m/s, no safe trial as 0 (measured) | best safe speed m/s, runs with a safe trial "
         "(measured) | best safe speed (paper) | runs without a safe trial |"
         + "".join(f" {x} |" for x in extra),
         "|---" * (8 + len(extra)) + "|"]
    for c in p.summary["cells"]:
        d, a = c["damage"], c["algorithm"]
        paper = PAPER_UNSAFE.get(a, {"all": "(not in the paper)"})
        pu = paper.get(d, paper.get("all", "?"))
        label = f"{DAMAGE_NUMBER.get(d, '?')}: {d}"
        values = [report.fmt_q(c[col], 3) for col in cols["speeds"]]
        values += [report.fmt_pct(c[cols["recovered"]])] if cols["recovered"] else []
        L.append(f"| {label} | {p.label(a)} | {report.fmt_q(c['unsafe_trials'], 1)} | {pu} | "
                 f"{report.fmt_q(c['best_safe_speed_no_safe_as_0'], 3)} | {report.fmt_q(c['best_safe_speed'], 3)} | "
                 f"{PAPER_SPEED.get(a, '(not in the paper)')} | {c['runs_without_safe_trial']} |"
                 + "".join(f" {v} |" for v in values))
    return L


def tests_table(p):
    L = [f"These are {report.SECONDARY_LABEL}. Two-sided Wilcoxon signed-rank tests on runs paired by (map, "
         "replicate): for one damage the algorithms' runs with the same map and replicate share the map and the "
         "replicate seed, so every trial meets the same noise draw (docs/experiment.md, \"Statistics\"). Holm p: "
         "corrected within each damage and metric, over all algorithm pairs. A12: Vargha-Delaney probability that "
         "a run of the first algorithm has the larger value (ties count half; 0.5: no difference). Best safe "
         "speed counts a run without a safe trial as 0.", "",
         "| damage | pair | pairs | best safe speed: Holm p | A12 | unsafe trials: Holm p | A12 |",
         "|---" * 7 + "|"]
    for t in p.summary["tests"]:
        pair = f"{p.label(t['a'])} vs {p.label(t['b'])}"
        cols = [str(t["pairs"])]
        for metric in report.PAIRED_METRICS:
            cols += [report.fmt_p(t[f"p_holm_{metric}"]), report.fmt_a12(t[f"a12_{metric}"])]
        L.append(f"| {t['damage']} | {pair} | " + " | ".join(cols) + " |")
    return L


def figures(p, out_dir, stem, draw):
    """The figures' file names beside the page (`stem`_fig_*.png); drawn there when `draw`."""
    names = ["fig_comparison.png", "fig_maps.png"]
    if report.curves_path(p.dir):
        names.append("fig_curves.png")
    if draw:
        report.write_figures(p.dir, p.rows, p.summary, p.algorithms, out_dir, prefix=f"{stem}_")
    return [f"{stem}_{n}" for n in names]


def preset_section(p, args, out_dir, stem, h):
    """The whole report of one preset; `h` is the heading prefix of its sections ("##" or "###")."""
    L = []
    if p.name not in ("paper.yaml", "safe-ite.yaml"):
        L += [f"> **These are the results of the `{p.name}` preset, NOT a full preset** "
              "(`experiments/paper.yaml`, `experiments/safe-ite.yaml`). Its maps are small and its budget short: "
              "the numbers show that the pipeline works, they are not evidence for or against the paper's claims."
              + small_sample_note(p.summary), ""]
    runs_per = sorted({c["runs"] for c in p.summary["cells"]})
    n_maps = len({r["map"] for r in p.rows})
    L += [f"Preset `{p.name}`: {len(p.rows)} runs = {len(p.summary['damages'])} damages x "
          f"{len(p.summary['algorithms'])} algorithms x {n_maps} maps x "
          f"{max(int(r['replicate']) for r in p.rows)} replicates, {p.trials} trials each "
          f"({', '.join(map(str, runs_per))} runs per damage and algorithm).", ""]
    L += [f"{h} Provenance", ""] + provenance(p, args.commit, args.root) + [""]
    L += [f"{h} Measured beside the paper", ""] + measured_table(p) + [""]
    L += report.map_effects_markdown(p.summary, h) + [""]
    L += report.per_map_markdown(p.summary, h) + [""]
    L += [f"{h} Secondary: pairwise tests on pairs of (map, replicate)", ""] + tests_table(p) + [""]
    L += [f"{h} Figures", ""]
    for f in figures(p, out_dir, stem, args.figures):
        L += [f"![{f}]({f})", ""]
    L += ["fig_comparison: best safe speed of every run (as measured; as re-validated, when it was run) and unsafe "
          "trials; black lines: medians (the paper's Fig. 2 layout; solid: over the runs with a safe trial, dashed: "
          "runs without a safe trial counted as 0, drawn as crosses at 0). fig_maps: each map's median, one line "
          "per map. fig_curves: median best safe speed after each trial.", ""]
    L += [f"{h} The issue's targets", "", "| target | damage | result | measured |", "|---|---|---|---|"]
    tg = targets(p.summary, p.trials, p.budget())
    for name, d, met, detail in tg:
        L.append(f"| {name} | {d} | {'met' if met else '**not met**'} | {detail} |")
    L += ["", f"{sum(1 for t in tg if t[2])} of {len(tg)} target checks met (the p-value targets use the "
          "secondary pairs test).", ""]
    import videos_md  # the clips of `safe-ite videos DIR`, if it was run
    L.extend(line.replace("## ", h + " ", 1) if line.startswith("## ") else line
             for line in videos_md.section(p.dir, out_dir, stem, copy=args.figures, label=p.label))
    return L


def side_by_side(presets):
    """One row per (damage, algorithm), the presets' medians next to each other."""
    L = ["Medians over all runs of a damage and algorithm (best safe speed counts a run without a safe "
         "trial as 0). `paper.yaml` makes the paper's choices; `safe-ite.yaml` keeps our earlier choices "
         "(EHVI reference at the map's highest safety value, tried cells not proposed again, per-map "
         "thresholds) and adds our algorithms (experiments/*.yaml say why).", ""]
    head = "| damage | algorithm |"
    for p in presets:
        head += f" `{p.name}` unsafe trials | best safe speed m/s | no safe trial |"
    L += [head, "|---" * (2 + 3 * len(presets)) + "|"]
    keys = []
    for p in presets:
        for c in p.summary["cells"]:
            if (c["damage"], c["algorithm"]) not in keys:
                keys.append((c["damage"], c["algorithm"]))
    damages = report.ordered({k[0] for k in keys}, presets[0].summary["damages"])
    algos = []
    for p in presets:
        algos += [a for a in p.summary["algorithms"] if a not in algos]
    keys.sort(key=lambda k: (damages.index(k[0]), algos.index(k[1])))
    label = {}
    for p in reversed(presets):
        label.update(p.summary["algorithm_titles"])
    for d, a in keys:
        row = f"| {DAMAGE_NUMBER.get(d, '?')}: {d} | {label.get(a, a)} |"
        for p in presets:
            c = cell_of(p.summary, d, a)
            row += (f" {fmt(c['unsafe_trials'][1], 1)} | {fmt(c['best_safe_speed_no_safe_as_0'][1], 3)} | "
                    f"{c['runs_without_safe_trial']} of {c['runs']} |" if c else " - | - | - |")
        L.append(row)
    return L


def why_section(first, args):
    """The prior diagnostics of the first preset: from the trial logs and --transfer, or from the
    diagnostics.json an exported folder keeps (scripts/export_results.py --transfer); [] if neither."""
    import prior_diagnostics
    saved = os.path.join(first.dir, "diagnostics.json")
    if args.transfer:
        text = prior_diagnostics.diagnostics_markdown(first.dir, args.transfer, first.label)
        source = f"`safe-ite map transfer` ground truth in `{display_path(args.transfer, args.root)}`"
    elif os.path.exists(saved):
        with open(saved) as f:
            text = prior_diagnostics.render(json.load(f), first.label)
        source = (f"`safe-ite map transfer` ground truth, as kept in "
                  f"`{display_path(saved, args.root)}` when the folder was exported")
    else:
        return []
    return ["## Why: what the maps predicted, and what the damaged robot allowed", "",
            f"Generated by scripts/prior_diagnostics.py from the trial logs of `{first.name}` and from {source}.", "",
            text.strip(), ""]


def page(args):
    """The page's text; its figures drawn beside args.out when args.figures. `args`: dirs, out,
    discussion, transfer, commit, root (paths on the page are shown relative to it), figures, options."""
    presets = [Preset(d, args.options) for d in args.dirs]
    stems = [p.stem for p in presets]
    for i, p in enumerate(presets):  # two runs of one preset: their figures must not overwrite each other
        if stems.count(p.stem) > 1:
            p.stem += f"{i + 1}"
    # The figures and clips beside the results file, so that the Markdown links work wherever DIR was.
    out_dir = os.path.dirname(os.path.abspath(args.out))
    stem = os.path.splitext(os.path.basename(args.out))[0]
    L = ["# Results: IT&E vs MO-IT&E vs sIT&E on the damaged simulated crawler", "",
         "<!-- Generated by scripts/results_md.py from runs.csv; do not edit by hand. -->", ""]
    preface = getattr(args, "preface", "")
    if preface and os.path.exists(preface):  # people-written text that frames the page (e.g. development results)
        with open(preface) as f:
            L += [f"<!-- From {display_path(preface, args.root)} (written by people). -->", "", f.read().strip(), ""]
    if len(presets) == 1:
        L += preset_section(presets[0], args, out_dir, stem, "##")
    else:
        L += ["## The presets side by side", ""] + side_by_side(presets) + [""]
        for p in presets:
            L += [f"## Preset `{p.name}`", ""] + preset_section(p, args, out_dir, f"{stem}_{p.stem}", "###")
    L += why_section(presets[0], args)
    discussion = display_path(args.discussion, args.root)
    L += ["## Discussion of the differences", "",
          f"<!-- From {discussion} "
          "(written by people, kept short); the rest of this file is generated. -->", ""]
    if os.path.exists(args.discussion):
        with open(args.discussion) as f:
            L.append(f.read().strip())
    else:
        L.append(f"*No discussion written yet ({discussion} does not exist).*")
    L.append("")
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dirs", nargs="+", metavar="DIR",
                    help="experiment output folder(s) (each holds runs.csv); several: the presets side by side")
    ap.add_argument("--out", default=os.path.join(SOURCE, "docs", "results.md"))
    ap.add_argument("--discussion", default=os.path.join(SOURCE, "experiments", "discussion.md"))
    ap.add_argument("--preface", default="", help="people-written text put at the top of the page")
    ap.add_argument("--transfer", default="",
                    help="folder of `safe-ite map transfer --damage all --csv map<k>.csv` files for the first "
                         "experiment's maps: adds the prior diagnostics section (scripts/prior_diagnostics.py)")
    ap.add_argument("--commit", default="",
                    help="git commit of the binary that ran the experiment, if timing.json does not name it "
                         "(experiments run before safe-ite 0.2.0)")
    ap.add_argument("--no-figures", dest="figures", action="store_false", help="write the page only")
    report.add_options(ap)
    args = ap.parse_args()
    args.options = report.options_of(args)
    args.root = SOURCE
    text = page(args)
    with open(args.out, "w") as f:
        f.write(text)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
