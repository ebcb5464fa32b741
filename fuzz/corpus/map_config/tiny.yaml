robot: /work/main/configs/icub_crawler.yaml
seed: 3
evaluations: 300
checkpoint_every: 100
stats_every: 100
threads: 1
episode_duration: 1.0
archive:
  dimensions:
    - {name: left_arm, bins: 3, lower: 0.0, upper: 1.0}
    - {name: right_leg, bins: 3, lower: 0.0, upper: 1.0}
    - {name: safety, bins: 4, lower: 1.0, upper: 2.2}
  measures: [speed, safety]
map_elites:
  initial_batch: 50
  batch_size: 25
  variation: {operator: gaussian, sigma: 0.1, rate: 1.0}
safety_threshold: {measure: safety, percentile: 50}
