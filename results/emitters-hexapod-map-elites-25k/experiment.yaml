# Resolved by safe-ite experiment from /work/main/experiments/emitters/hexapod-map-elites-25k.yaml
maps:
  config: /work/main/configs/map_hexapod.yaml
  seeds: [51, 52, 53]
  evaluations: 25000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/main/results/emitters-hexapod-map-elites-25k/maps/map1.h5, /work/main/results/emitters-hexapod-map-elites-25k/maps/map2.h5, /work/main/results/emitters-hexapod-map-elites-25k/maps/map3.h5]
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front, removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur, passive_right_rear_tibia, two_legs_removed, combined]
algorithms: [ite, site]
replicates: 10
seed: 1
trials: 20
noise: true
safety_measures: []
adapt: {allow_repeats: true, budget: 2.0, budget_accounting: observed, budget_acquisition: eci, budget_calibration: true, budget_floor: 0.4, budget_spending: 1.0, budget_tolerance: 0.0, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: matern52, length_scale: 0.4, noise: 0.001, offset_variance: 0.0, reference: {speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, max_over: predicted_safe, ratio_rule: true}, thresholds: []}
revalidation: {noisy: 5, noise_free: 1}

