# The hexapod's CVT map (configs/map_hexapod.yaml: same archive, measures, random start and threshold
# rule) filled by CMA-MAE emitters instead of MAP-Elites' variation (issue 27): compared by the
# adaptation outcome in experiments/emitters/ (docs/performance.md, "Emitters on the crawler").
# safe-ite map build --config configs/map_hexapod_cma_mae.yaml --out maps/hexapod_cma_mae.h5
robot: hexapod.yaml               # relative to this file
seed: 1
evaluations: 100000               # budget (Nature: 40M on a cluster; docs/performance.md gives the cost)
checkpoint_every: 10000           # evaluations between atomic checkpoints into the output map
stats_every: 2000                 # evaluations between lines of MAP.stats.jsonl
threads: 0                        # 0: every core

archive:
  type: cvt
  centroids: 10000                # K cells (Nature's grid had 15,625 duty-factor cells, ~13,000 filled after 40M evaluations)
  samples: 200000                 # S = 20 K uniform samples of the box for the k-means
  # Descriptor: the 6 duty factors + the safety measure (95th percentile of the summed ground normal
  # force, body weights). Random controllers have safety 1.2-3.0 BW, the tripod reference 2.8 BW.
  dimensions:
    - {name: left_front, lower: 0.0, upper: 1.0}
    - {name: left_middle, lower: 0.0, upper: 1.0}
    - {name: left_rear, lower: 0.0, upper: 1.0}
    - {name: right_front, lower: 0.0, upper: 1.0}
    - {name: right_middle, lower: 0.0, upper: 1.0}
    - {name: right_rear, lower: 0.0, upper: 1.0}
    - {name: safety, lower: 1.0, upper: 4.0}
  # Every elite stores these measured values (speed m/s, forces in body weights, torque N m).
  measures: [speed, safety, peak_force, mean_torque, lateral_speed, left_front, left_middle, left_rear,
             right_front, right_middle, right_rear]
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
