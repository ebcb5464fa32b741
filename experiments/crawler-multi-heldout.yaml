# site-multi on the crawling iCub-like robot (issue 24, deliverable 4, the crawler's held-out run):
# experiments/hexapod-multi-heldout.yaml's design on the other robot. Each map built on the nominal
# model and again across each built-in gap profile at its mean (maps.gap_profiles; 4 maps per seed),
# then every run adapts on a fresh draw of a gap (gaps:) plus a damage. Compared: sIT&E on the nominal
# map, site-multi weighing the 4 maps, sIT&E on the map of the run's own profile (the oracle), IT&E,
# and the simplest baseline that could explain a safe result (random-mapsafe).
# 4 gaps x 2 damages x 5 algorithms x 3 maps x 5 replicates = 600 runs.
#   safe-ite experiment --config experiments/crawler-multi-heldout.yaml --out results/crawler-multi-heldout --threads 2
# Nothing was tuned on this robot for site-multi: its choices (mixture selection, likelihood of every
# model) are the defaults frozen from the hexapod's development run (experiments/hexapod-multi.yaml);
# the adaptation settings are the crawler's defaults (the paper's). Map seeds 31-33 are used by no
# other experiment. Small maps (10,000 evaluations), as on the hexapod.
maps:
  config: ../configs/map_icub_crawler.yaml
  seeds: [31, 32, 33]
  evaluations: 10000
  gap_profiles: [gap-easy, gap-medium, gap-hard]
damages: [locked_hip, combined]
gaps: [nominal, gap-easy, gap-medium, gap-hard]
algorithms: [ite, site, site-multi, random-mapsafe]
oracle: [site]
replicates: 5
seed: 101
trials: 20
noise: true
