# site-multi on the hexapod (issue 24, deliverable 4, held-out run): each map built on the nominal
# model and again across each built-in gap profile at its mean (maps.gap_profiles; 4 maps per seed),
# then every run adapts on a fresh draw of a gap (gaps:) plus a damage. Compared: sIT&E on the nominal
# map, site-multi weighing the 4 maps, sIT&E on the map of the run's own profile (the oracle, oracle:),
# IT&E, and the simplest baseline that could explain a safe result (random-mapsafe).
# 4 gaps x 2 damages x 5 algorithms x 3 maps x 5 replicates = 600 runs.
#   safe-ite experiment --config experiments/hexapod-multi-heldout.yaml --out results/hexapod-multi-heldout --threads 2
# Held-out seeds (21-23): run once, after site-multi's choices were made on experiments/hexapod-multi.yaml's
# seeds 11-13 (mixture selection, likelihood of every model: the defaults, frozen) and nothing else
# changed. Small maps (10,000 evaluations) to fit one session.
maps:
  config: ../configs/map_hexapod.yaml
  seeds: [21, 22, 23]
  evaluations: 10000
  gap_profiles: [gap-easy, gap-medium, gap-hard]
damages: [removed_left_middle, combined]
gaps: [nominal, gap-easy, gap-medium, gap-hard]
algorithms: [ite, site, site-multi, random-mapsafe]
oracle: [site]
replicates: 5
seed: 101   # replicate seeds other than the development run's too
trials: 20
noise: true
safety_measures: []
adapt:          # experiments/hexapod.yaml's (IT&E's settings, Cully et al. 2015)
  kernel: matern52
  length_scale: 0.4
  noise: 0.001
  kappa: 0.05
  allow_repeats: true
  stopping: {ratio_rule: true, alpha: 0.9}
