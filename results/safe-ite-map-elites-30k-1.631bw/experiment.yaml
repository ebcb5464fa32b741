# Resolved by safe-ite experiment from /work/runs/safe-ite-me30-1.631.yaml
maps:
  config: /work/main/configs/map_icub_crawler.yaml
  seeds: [1, 2, 3, 4]
  evaluations: 30000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/runs/paper-maps/maps/map1.h5, /work/runs/paper-maps/maps/map2.h5, /work/runs/paper-maps/maps/map3.h5, /work/runs/paper-maps/maps/map4.h5]
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, moite, site, site-delta, site-budget, safeopt]
replicates: 20
seed: 1
trials: 30
noise: true
safety_measures: []
adapt: {allow_repeats: false, budget: 2.0, budget_accounting: observed, budget_acquisition: eci, budget_calibration: true, budget_floor: 0.4, budget_spending: 1.0, budget_tolerance: 0.0, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: squared_exponential, length_scale: 0.1, noise: 0.01, offset_variance: 0.0, reference: {speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, ratio_rule: false}, thresholds: [1.631]}
revalidation: {noisy: 5, noise_free: 1}

