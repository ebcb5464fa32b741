# Our recommended setup: the paper's damages and models, our choices where the paper leaves them
# open, and the algorithms beyond the paper (site-delta, site-budget, safeopt), against the paper's three.
# 4 maps x 4 damages x 6 algorithms x 20 replicates = 1,920 adaptations of 30 trials.
#   safe-ite experiment --config experiments/safe-ite.yaml --out results/safe-ite --threads 2
# Its maps are CMA-MAE's at 15,000 evaluations (issue 27): 4 x 107 s to build on 2 idle cores
# against 4 x 220-230 s for MAP-Elites' 30,000, and the whole preset took 17 min 11 s end to end
# (docs/performance.md, "The safe-ite.yaml preset on CMA-MAE maps", which also gives the outcome
# against MAP-Elites' maps). Until 2026-12-25 it used the paper preset's MAP-Elites maps; those
# runs are results/safe-ite-map-elites-30k, and docs/results.md compares the presets on them.
# For a hard bound on failures the held-out benchmark (docs/results-benchmark.md) recommends site-stop-b
# (sIT&E until 2 unsafe trials, then the safest cell): site-budget did not beat it there. site-budget stays
# here so that this preset's runs stay comparable with results/safe-ite-map-elites-30k run for run.
# experiments/paper.yaml names the source of every paper choice; here the differences are:
maps:
  config: ../configs/map_icub_crawler_cma_mae.yaml   # CMA-MAE emitters (docs/qd.md), the paper's grid
  seeds: [1, 2, 3, 4]
  evaluations: 15000            # half the paper preset's 30,000 (docs/performance.md)
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, moite, site, site-delta, site-budget, safeopt]
replicates: 20
seed: 1
trials: 30
noise: true
safety_measures: []
adapt:
  kernel: squared_exponential
  length_scale: 0.1
  signal_variance: 1.0
  noise: 0.01
  kappa: 0.05
  speed_scale: 0                # the map's best speed
  constraint_scale: 0.25
  thresholds: []                # each map's own calibrated threshold (the median of its elites' safety)
  allow_repeats: false          # a tried cell is not proposed again
  reference: {speed: 0.0, safety: map_max}   # MO-IT&E's reference at the map's highest safety value
  delta: 0.1                    # site-delta: P(safe) >= 0.9 for every trial
  budget: 2.0                   # site-budget: 2 unsafe trials expected over the whole run
  budget_spending: 1.0          # site-budget: front-loaded (trial t's weight 1/t)
  budget_floor: 0.4             # site-budget: while budget is left, P(unsafe) up to 0.4 per trial
  budget_tolerance: 0.0         # site-budget: once spent, only the safest cell (0.05 added unsafe trials)
  budget_calibration: true      # site-budget: cap x min(1, predicted / observed unsafe trials so far)
  beta: 2.0                     # safeopt: mu +- 2 sigma
