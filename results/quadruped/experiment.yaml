# Resolved by safe-ite experiment from /work/main/experiments/quadruped.yaml
maps:
  config: /work/main/configs/map_quadruped.yaml
  seeds: [21, 22, 23]
  evaluations: 30000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/main/results/quadruped/maps/map1.h5, /work/main/results/quadruped/maps/map2.h5, /work/main/results/quadruped/maps/map3.h5]
damages: [locked_front_right_knee, weak_rear_left_hip, shortened_front_left_calf, passive_rear_right_knee, combined]
algorithms: [ite, site, site-delta, random-mapsafe]
replicates: 10
seed: 1
trials: 20
noise: true
safety_measures: [safety, peak_torque_ratio, max_tilt]
adapt: {allow_repeats: false, constraint_scale: [0.25, 0.05, 3.0], delta: 0.1, kappa: 0.05, kernel: squared_exponential, length_scale: 0.2, noise: 0.01, offset_variance: 0.0, reference: {speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, ratio_rule: false}, thresholds: [1.8, 0.95, 15.0]}
revalidation: {noisy: 5, noise_free: 1}

