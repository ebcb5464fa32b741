# Resolved by safe-ite experiment from /work/main/experiments/paper.yaml
maps:
  config: /work/main/configs/map_icub_crawler.yaml
  seeds: [1, 2, 3, 4]
  evaluations: 30000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/main/results/paper/maps/map1.h5, /work/main/results/paper/maps/map2.h5, /work/main/results/paper/maps/map3.h5, /work/main/results/paper/maps/map4.h5]
  threshold: pooled
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, moite, site]
replicates: 20
seed: 1
trials: 30
noise: true
safety_measures: []
adapt: {allow_repeats: true, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: squared_exponential, length_scale: 0.1, noise: 0.01, offset_variance: 0.0, reference: {safety: 20.0, speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, ratio_rule: false}, thresholds: []}
revalidation: {noisy: 5, noise_free: 1}

