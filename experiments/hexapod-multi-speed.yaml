# site-multi with MLEI's speed-only likelihood (multi_map_likelihood: speed) on the maps and runs of
# experiments/hexapod-multi.yaml (same maps, gaps, damages, seeds: paired with its runs), to choose
# site-multi's default on development seeds (docs/reality-gap.md, "site-multi on the hexapod").
#   safe-ite experiment --config experiments/hexapod-multi-speed.yaml --out results/hexapod-multi-speed --threads 2
maps:
  config: ../configs/map_hexapod.yaml
  seeds: [11, 12, 13]
  evaluations: 10000
  paths: [../results/hexapod-multi/maps/map1.h5, ../results/hexapod-multi/maps/map2.h5, ../results/hexapod-multi/maps/map3.h5]
  gap_profiles: [gap-easy, gap-medium, gap-hard]
damages: [removed_left_middle, combined]
gaps: [nominal, gap-easy, gap-medium, gap-hard]
algorithms: [site-multi]
replicates: 5
seed: 1
trials: 20
noise: true
safety_measures: []
adapt:
  kernel: matern52
  length_scale: 0.4
  noise: 0.001
  kappa: 0.05
  allow_repeats: true
  stopping: {ratio_rule: true, alpha: 0.9}
  multi_map_likelihood: speed
