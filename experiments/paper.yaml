# The paper's comparison (Papaspyros et al. 2016, Fig. 2): 4 maps x 4 damages x 4 algorithms x
# 20 replicates = 1,280 adaptations of 30 trials on the damaged simulated robot with per-trial noise.
#   safe-ite experiment --config experiments/paper.yaml --out results/paper --threads 2
# docs/experiment.md describes every key; hours of CPU (the four 150k-evaluation maps dominate).
maps:
  config: ../configs/map_icub_crawler.yaml   # relative to this file; built if missing, reused if present
  seeds: [1, 2, 3, 4]                        # one independent map per seed
  # paths: [maps/map1.h5, ...]               # default: <out>/maps/map<k>.h5
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]   # the paper's 1-4
algorithms: [ite, moite, site, site-delta]
replicates: 20          # noise seeds per map (the same seeds for every damage and algorithm)
seed: 1                 # replicate r of map k gets seed + 1000 (k - 1) + (r - 1)
trials: 30
noise: true             # the robot file's per-trial noise (initial state, friction, measurement)
safety_measures: []     # empty: the map's calibrated threshold measure (safety)
adapt:                  # shared settings for ite::parse_adapt_config (docs/adaptation.md); the paper's
  kernel: squared_exponential
  length_scale: 0.1
  noise: 0.01
  constraint_scale: 0.25
  kappa: 0.05
  delta: 0.1
