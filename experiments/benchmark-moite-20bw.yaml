# MO-IT&E at the paper's EHVI reference point on the held-out maps (docs/benchmark.md): the main
# held-out run (experiments/benchmark.yaml) puts the reference at each map's highest safety value
# (map_max, our choice); the paper's limbo code put it at 20 BW. Same maps, seeds and settings, only
# MO-IT&E and sIT&E (sIT&E's runs are the main run's, again: the same seeds give the same runs, so
# this folder's comparisons pair them) and `reference.safety: 20.0`. 16 maps x 4 damages x 2
# algorithms x 5 replicates = 640 adaptations.
#   safe-ite experiment --config experiments/benchmark-moite-20bw.yaml --out results/benchmark-moite-20bw --threads 2
# A test checks that nothing else differs from experiments/benchmark.yaml.
maps:
  config: ../configs/map_icub_crawler.yaml   # 30,000 evaluations, 5 s episodes
  seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
  paths: [../maps/heldout/map1.h5, ../maps/heldout/map2.h5, ../maps/heldout/map3.h5, ../maps/heldout/map4.h5,
          ../maps/heldout/map5.h5, ../maps/heldout/map6.h5, ../maps/heldout/map7.h5, ../maps/heldout/map8.h5,
          ../maps/heldout/map9.h5, ../maps/heldout/map10.h5, ../maps/heldout/map11.h5, ../maps/heldout/map12.h5,
          ../maps/heldout/map13.h5, ../maps/heldout/map14.h5, ../maps/heldout/map15.h5, ../maps/heldout/map16.h5]
  threshold: per_map        # each map's own calibrated threshold: the median of its elites' safety
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [moite, site]   # MO-IT&E at the paper's reference, sIT&E to pair it with
replicates: 5            # the map is the unit of inference: budget on maps, not on noise replicates
seed: 1                  # replicate r of map k gets seed + 1000 (k - 1) + (r - 1)
trials: 30
noise: true
safety_measures: []      # one constraint: the map's safety measure
# What is frozen: every option's registered default (`safe-ite algorithms`; summary.json keeps its
# defaults_fingerprint) and these settings, the safe-ite preset's where it has them:
adapt:
  allow_repeats: false                       # a tried cell is not proposed again
  reference: {speed: 0.0, safety: 20.0}      # MO-IT&E's reference: the paper's 20 BW (limbo's code)
  budget: 2.0                                # (unused here; kept so that only the reference differs)
  stop_b: 2
