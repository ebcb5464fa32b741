# Resolved by safe-ite experiment from /work/main/experiments/hexapod-multi-heldout.yaml
maps:
  config: /work/main/configs/map_hexapod.yaml
  seeds: [21, 22, 23]
  evaluations: 10000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/runs/hexapod-multi-heldout/out/maps/map1.h5, /work/runs/hexapod-multi-heldout/out/maps/map2.h5, /work/runs/hexapod-multi-heldout/out/maps/map3.h5]
  gap_profiles: [gap-easy, gap-medium, gap-hard]
damages: [removed_left_middle, combined]
gaps: [nominal, gap-easy, gap-medium, gap-hard]
algorithms: [ite, site, site-multi, random-mapsafe]
oracle: [site]
replicates: 5
seed: 101
trials: 20
noise: true
safety_measures: []
adapt: {allow_repeats: true, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: matern52, length_scale: 0.4, noise: 0.001, offset_variance: 0.0, reference: {speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, max_over: predicted_safe, ratio_rule: true}, thresholds: []}
revalidation: {noisy: 5, noise_free: 1}

