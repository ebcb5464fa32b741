# Issue 27, deliverable 3: do maps built with cheaper contact physics (PGS with 10 iterations,
# configs/map_icub_crawler_pgs10.yaml: 16-22% faster per CPU-second in bench_physics) give the same
# adaptation outcome on the crawler with its own (default, Newton) physics? Identical to
# crawler-map-elites-30k.yaml but for maps.config (the same map seeds 51-53, budget, damages,
# algorithms, replicates and adapt block), so scripts/merge_runs.py pairs the two folders run by run;
# the maps keep the robot file's hash, and every trial runs on the default physics.
#   safe-ite experiment --config experiments/emitters/crawler-physics-pgs10.yaml --out results/emitters-crawler-physics-pgs10 --threads 2
#   scripts/merge_runs.py --out results/emitters-crawler-physics map-elites-30k=results/emitters-crawler-map-elites-30k pgs10=results/emitters-crawler-physics-pgs10
#   scripts/report.py results/emitters-crawler-physics --compare site@pgs10:site@map-elites-30k --compare ite@pgs10:ite@map-elites-30k
# Results: docs/performance.md, "Cheaper physics settings" (unsafe trials move by up to 1.7; not kept).
maps:
  config: ../../configs/map_icub_crawler_pgs10.yaml
  seeds: [51, 52, 53]
  evaluations: 30000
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
