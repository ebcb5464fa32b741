# configs/map_icub_crawler.yaml with cheaper contact physics for the map's evaluations only (issue
# 27, deliverable 3; docs/maps.md, "Physics overrides"): PGS with 10 iterations instead of the
# model's Newton with 30. bench_physics (docs/performance.md, "Cheaper physics settings") measured it
# 16-22% faster per CPU-second on the three built-in robots (crawler 1.16x), but it moves their
# reference gaits by up to 0.004 m/s and 0.077 BW (crawler: -0.002 m/s, +0.010 BW; random crawler
# gaits up to 0.021 m/s). The map keeps configs/icub_crawler.yaml's hash, so it adapts on the robot
# with its own (default) physics: experiments/emitters/crawler-physics-pgs10.yaml measures whether
# the adaptation outcome stays the same.
# safe-ite map build --config configs/map_icub_crawler_pgs10.yaml --out maps/map1_pgs10.h5
robot: icub_crawler.yaml          # relative to this file
seed: 1
evaluations: 30000                # budget: about 1,700 filled cells (docs/maps.md gives coverage and cost)
checkpoint_every: 5000            # evaluations between atomic checkpoints into the output map
stats_every: 1000                 # evaluations between lines of MAP.stats.jsonl
threads: 0                        # 0: every core
physics: {solver: pgs, iterations: 10}   # over the robot file's settings, for this map's evaluations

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
  batch_size: 256                 # then variations of uniformly chosen elites
  variation: {operator: iso_line_dd, iso_sigma: 0.02, line_sigma: 0.2}

# The adaptation's safety threshold, stored in the map: this percentile of the elites' safety.
safety_threshold: {measure: safety, percentile: 50}
