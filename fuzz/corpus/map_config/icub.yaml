# The paper-size behavior-performance map of the crawling iCub-like robot (docs/maps.md).
# safe-ite map build --config configs/map_icub_crawler.yaml --out maps/map1.h5
robot: icub_crawler.yaml          # relative to this file
seed: 1
evaluations: 150000               # budget; docs/maps.md gives coverage and cost on 2 cores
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
  batch_size: 256                 # then variations of uniformly chosen elites
  variation: {operator: iso_line_dd, iso_sigma: 0.02, line_sigma: 0.2}

# The adaptation's safety threshold, stored in the map: this percentile of the elites' safety.
safety_threshold: {measure: safety, percentile: 50}
