# Resolved by safe-ite experiment from /work/main/experiments/hexapod-nature-cma-mae.yaml
maps:
  config: /work/main/configs/map_hexapod_nature_cma_mae.yaml
  seeds: [1, 2, 3]
  evaluations: 300000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/main/results/hexapod-nature-cma-mae/maps/map1.h5, /work/main/results/hexapod-nature-cma-mae/maps/map2.h5, /work/main/results/hexapod-nature-cma-mae/maps/map3.h5]
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front, removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur, passive_right_rear_tibia, two_legs_removed, combined]
algorithms: [ite]
replicates: 20
seed: 1
trials: 20
noise: true
safety_measures: []
adapt: {allow_repeats: true, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: matern52, length_scale: 0.4, noise: 0.001, offset_variance: 0.0, reference: {speed: 0.0}, signal_variance: 1.0, speed_scale: 0.2, stopping: {alpha: 0.9, max_over: predicted_safe, ratio_rule: true}, thresholds: []}
revalidation: {noisy: 5, noise_free: 1}

