# Sensitivity (docs/benchmark.md): experiments/benchmark-dev.yaml with adapt.constraint_scale: [0.1],
# on the development maps, for the five algorithms whose comparisons it could change. 4 maps x 4
# damages x 5 algorithms x 5 replicates = 400 adaptations of 30 trials.
#   safe-ite experiment --config experiments/sensitivity/constraint-scale-0.1.yaml --out results/sensitivity-constraint-scale-0.1 --threads 2
maps:
  config: ../../configs/map_icub_crawler.yaml   # 30,000 evaluations, 5 s episodes
  seeds: [1, 2, 3, 4]
  paths: [../../maps/dev/map1.h5, ../../maps/dev/map2.h5, ../../maps/dev/map3.h5, ../../maps/dev/map4.h5]
  threshold: per_map        # each map's own calibrated threshold: the median of its elites' safety
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, site, site-budget, site-stop-b, random-mapsafe]   # whose comparisons the value could change
replicates: 5            # the map is the unit of inference: budget on maps, not on noise replicates
seed: 1                  # replicate r of map k gets seed + 1000 (k - 1) + (r - 1)
trials: 30
noise: true
safety_measures: []      # one constraint: the map's safety measure
# What is frozen: every option's registered default (`safe-ite algorithms`; summary.json keeps its
# defaults_fingerprint) and these settings, the safe-ite preset's where it has them:
adapt:
  allow_repeats: false                       # a tried cell is not proposed again
  reference: {speed: 0.0, safety: map_max}   # MO-IT&E's reference: the map's highest safety value
  budget: 2.0                                # site-budget: B = 2 expected unsafe trials (safe-ite.yaml's)
  stop_b: 2                                  # site-stop-b: the same B, counted in unsafe trials
  constraint_scale: [0.1]                   # the varied value (default 0.25 BW per GP unit)
