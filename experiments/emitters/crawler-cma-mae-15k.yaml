# Issue 27's goal on the crawler, "a map that gives the same adaptation outcome with half the
# evaluations": CMA-MAE emitters at half the evaluations.
# The three crawler presets of experiments/emitters/ differ only in their maps (map config and budget); the
# same fresh map seeds (51-53, used by no other preset and by no choice: the emitters' settings are
# the CMA-MAE paper's, untuned), damages, algorithms, replicates and adapt block (safe-ite.yaml's).
#   safe-ite experiment --config experiments/emitters/crawler-cma-mae-15k.yaml --out results/emitters-crawler-cma-mae-15k --threads 2
# Results: docs/performance.md, "Emitters on the crawler".
maps:
  config: ../../configs/map_icub_crawler_cma_mae.yaml
  seeds: [51, 52, 53]
  evaluations: 15000
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, site]
replicates: 10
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
