# Resolved by safe-ite experiment from /work/main/experiments/benchmark-moite-20bw.yaml
maps:
  config: /work/main/configs/map_icub_crawler.yaml
  seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
  evaluations: 30000
  initial_batch: 1000
  episode_duration: 0
  paths: [/work/main/maps/heldout/map1.h5, /work/main/maps/heldout/map2.h5, /work/main/maps/heldout/map3.h5, /work/main/maps/heldout/map4.h5, /work/main/maps/heldout/map5.h5, /work/main/maps/heldout/map6.h5, /work/main/maps/heldout/map7.h5, /work/main/maps/heldout/map8.h5, /work/main/maps/heldout/map9.h5, /work/main/maps/heldout/map10.h5, /work/main/maps/heldout/map11.h5, /work/main/maps/heldout/map12.h5, /work/main/maps/heldout/map13.h5, /work/main/maps/heldout/map14.h5, /work/main/maps/heldout/map15.h5, /work/main/maps/heldout/map16.h5]
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [moite, site]
replicates: 5
seed: 1
trials: 30
noise: true
safety_measures: []
adapt: {allow_repeats: false, budget: 2.0, budget_accounting: observed, budget_acquisition: eci, budget_calibration: true, budget_floor: 0.4, budget_spending: 1.0, budget_tolerance: 0.0, constraint_scale: [0.25], delta: 0.1, kappa: 0.05, kernel: squared_exponential, length_scale: 0.1, noise: 0.01, offset_variance: 0.0, reference: {safety: 20.0, speed: 0.0}, signal_variance: 1.0, speed_scale: 0.0, stopping: {alpha: 0.9, ratio_rule: false}, thresholds: []}
revalidation: {noisy: 5, noise_free: 1}

