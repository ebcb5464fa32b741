# The paper's pipeline at a size CI affords in a few minutes on 2 cores: 2 small maps (shorter
# episodes, few evaluations) x 4 damages x 4 algorithms x 2 replicates = 64 runs of 10 trials.
#   safe-ite experiment --config experiments/quick.yaml --out results/quick --threads 2
# Its numbers show that the pipeline works, not the paper's result (see docs/experiment.md).
maps:
  config: ../configs/map_icub_crawler.yaml
  seeds: [1, 2]
  evaluations: 2000
  episode_duration: 3.0   # s measured per episode, for the maps and the trials alike
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, moite, site, site-delta]
replicates: 2
seed: 1
trials: 10
noise: true
adapt:
  length_scale: 0.1
  noise: 0.01
  constraint_scale: 0.25
