# Cully et al.'s 5^6 grid (configs/map_hexapod_nature.yaml) filled by CMA-MAE emitters instead of
# MAP-Elites' variation (issue 25, deliverable 3; issue 27): the same archive, measures, random start
# and budget, so the two maps' best elites can be compared at equal evaluations (docs/performance.md,
# "Cully's grid: how long until the map passes the tripod").
# safe-ite map build --config configs/map_hexapod_nature_cma_mae.yaml --out maps/hexapod_nature_cma_mae.h5
robot: hexapod.yaml               # relative to this file
seed: 1
evaluations: 100000               # the point of comparison with MAP-Elites (its stats at 100k)
checkpoint_every: 20000           # evaluations between atomic checkpoints: the build resumes (--resume)
stats_every: 5000                 # evaluations between lines of MAP.stats.jsonl (the best elite's speed)
threads: 0                        # 0: every core

archive:
  # [ite] the duty factor of each leg, 5 bins per dimension, nothing else
  dimensions:
    - {name: left_front, bins: 5, lower: 0.0, upper: 1.0}
    - {name: left_middle, bins: 5, lower: 0.0, upper: 1.0}
    - {name: left_rear, bins: 5, lower: 0.0, upper: 1.0}
    - {name: right_front, bins: 5, lower: 0.0, upper: 1.0}
    - {name: right_middle, bins: 5, lower: 0.0, upper: 1.0}
    - {name: right_rear, bins: 5, lower: 0.0, upper: 1.0}
  # Every elite stores these measured values (speed m/s, forces in body weights, torque N m); the
  # safety values let sIT&E run on the same map afterwards.
  measures: [speed, safety, peak_force, mean_torque, lateral_speed, left_front, left_middle, left_rear,
             right_front, right_middle, right_rear]
  replacement: {rule: better}     # [ite] the faster controller keeps the cell
  qd_score_offset: -0.5           # m/s, below any valid gait's speed: every elite adds > 0

map_elites:
  initial_batch: 1000             # [ours] uniformly random controllers first
  # 15 CMA-MAE emitters of 36 each batch (the CMA-MAE paper's setting, docs/qd.md), each starting at
  # a uniformly chosen elite with sigma0 0.1; thresholds start at qd_score_offset
  emitters:
    - {type: cma_mae, count: 15, batch_size: 36, sigma0: 0.1, x0: elite}
  scheduler: {type: round_robin, active: 0}
  thresholds: {learning_rate: 0.01}

# The adaptation's safety threshold, stored in the map: this percentile of the elites' safety (sIT&E
# on this map; IT&E ignores it).
safety_threshold: {measure: safety, percentile: 50}
