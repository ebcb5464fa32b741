# The held-out benchmark (docs/benchmark.md): 16 maps that no design choice looked at (seeds
# 1001-1016, drawn once and frozen before any was built) x 4 damages x 14 algorithms x 5 replicates
# = 4,480 adaptations of 30 trials, each ending with its deployed gait re-validated.
#   safe-ite experiment --config experiments/benchmark.yaml --out results/benchmark --threads 2 [--resume]
# Run it only with frozen defaults: summary.json records `safe-ite algorithms --json`'s
# defaults_fingerprint, docs/benchmark.md the fingerprint they were frozen at.
# Everything but the map seeds and paths is experiments/benchmark-dev.yaml's.
maps:
  config: ../configs/map_icub_crawler.yaml   # 30,000 evaluations, 5 s episodes
  seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
  paths: [../maps/heldout/map1.h5, ../maps/heldout/map2.h5, ../maps/heldout/map3.h5, ../maps/heldout/map4.h5,
          ../maps/heldout/map5.h5, ../maps/heldout/map6.h5, ../maps/heldout/map7.h5, ../maps/heldout/map8.h5,
          ../maps/heldout/map9.h5, ../maps/heldout/map10.h5, ../maps/heldout/map11.h5, ../maps/heldout/map12.h5,
          ../maps/heldout/map13.h5, ../maps/heldout/map14.h5, ../maps/heldout/map15.h5, ../maps/heldout/map16.h5]
  threshold: per_map        # each map's own calibrated threshold: the median of its elites' safety
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
# The paper's three, ours, and the simple baselines and ablations (docs/adaptation.md, "Baselines
# and ablations"): what each of sIT&E's parts buys is read off against them.
algorithms: [ite, moite, site, site-delta, site-budget, safeopt,
             random-mapsafe, greedy-mapsafe, ucb-mapsafe, site-flat, site-speed-prior, site-safety-prior,
             site-stop-b, cbo]
replicates: 5            # the map is the unit of inference: budget on maps, not on noise replicates
seed: 1                  # replicate r of map k gets seed + 1000 (k - 1) + (r - 1)
trials: 30
noise: true
safety_measures: []      # one constraint: the map's safety measure
# What is frozen: every option's registered default (`safe-ite algorithms`; summary.json keeps its
# defaults_fingerprint) and these settings, the safe-ite preset's where it has them:
adapt:
  allow_repeats: false                       # a tried cell is not proposed again
  reference: {speed: 0.0, safety: map_max}   # MO-IT&E's reference: the map's highest safety value
  budget: 2.0                                # site-budget: B = 2 expected unsafe trials (safe-ite.yaml's)
  stop_b: 2                                  # site-stop-b: the same B, counted in unsafe trials
