# The crawler's map (configs/map_icub_crawler.yaml: same grid, measures, random start and threshold
# rule) filled by CMA-MAE emitters instead of MAP-Elites' variation (issue 27): compared by the
# adaptation outcome in experiments/emitters/ (docs/performance.md, "Emitters on the crawler").
# safe-ite map build --config configs/map_icub_crawler_cma_mae.yaml --out maps/crawler_cma_mae.h5
robot: icub_crawler.yaml          # relative to this file
seed: 1
evaluations: 30000                # budget: about 1,700 filled cells (docs/maps.md gives coverage and cost)
checkpoint_every: 5000            # evaluations between atomic checkpoints into the output map
stats_every: 1000                 # evaluations between lines of MAP.stats.jsonl
threads: 0                        # 0: every core

archive:
  # Descriptor: the 4 limb contact fractions + the safety measure (95th percentile of the summed
  # ground normal force, body weights). 5 x 5 x 5 x 5 x 12 = 7500 cells.
  dimensions:
    - {name: left_arm, bins: 5, lower: 0.0, upper: 1.0}
    - {name: right_arm, bins: 5, lower: 0.0, upper: 1.0}
    - {name: left_leg, bins: 5, lower: 0.0, upper: 1.0}
    - {name: right_leg, bins: 5, lower: 0.0, upper: 1.0}
    - {name: safety, bins: 12, lower: 1.0, upper: 2.2}
  # Every elite stores these measured values (speed m/s, forces in body weights, torque N m).
  measures: [speed, safety, peak_force, mean_torque, lateral_speed, left_arm, right_arm, left_leg, right_leg]
  replacement: {rule: better}
  qd_score_offset: -0.5           # m/s, below any valid gait's speed: every elite adds > 0

map_elites:
  initial_batch: 1000             # uniformly random controllers first
  # 15 CMA-MAE emitters of 36 each batch (the CMA-MAE paper's setting, docs/qd.md, untuned here),
  # each starting at a uniformly chosen elite with sigma0 0.1; thresholds start at qd_score_offset
  emitters:
    - {type: cma_mae, count: 15, batch_size: 36, sigma0: 0.1, x0: elite}
  scheduler: {type: round_robin, active: 0}
  thresholds: {learning_rate: 0.01}

# The adaptation's safety threshold, stored in the map: this percentile of the elites' safety.
safety_threshold: {measure: safety, percentile: 50}
