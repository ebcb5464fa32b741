# A realistic share of the paper preset, to measure the adaptation phase (docs/performance-experiment.md):
# 1 damage x 4 algorithms x 1 map x 20 replicates = 80 runs of 30 trials with the paper's 5 s episodes
# and per-trial noise. The map is smaller than the paper's (6,000 evaluations instead of 30,000) so
# that it builds in minutes; the trials cost the same.
#   safe-ite experiment --config experiments/perf.yaml --out results/perf --threads 2
maps:
  config: ../configs/map_icub_crawler.yaml
  seeds: [1]
  evaluations: 6000
damages: [locked_hip]
algorithms: [ite, moite, site, site-delta]
replicates: 20
seed: 1
trials: 30
noise: true
adapt:
  length_scale: 0.1
  noise: 0.01
  constraint_scale: 0.25
