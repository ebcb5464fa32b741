# Issue 27's half-the-evaluations goal checked on the held-out benchmark's 16 map seeds
# (1001-1016, docs/benchmark.md): CMA-MAE's 15,000-evaluation maps against the benchmark's
# MAP-Elites 30,000-evaluation maps, whose runs are committed in results/benchmark/.
# Everything but the maps (config, budget, no shipped paths: the maps are built in the output
# folder) is experiments/benchmark.yaml's, so scripts/merge_runs.py pairs the runs by damage, map
# seed and replicate (replicate r of map k gets seed + 1000 (k - 1) + (r - 1) in both). The
# emitter settings are the CMA-MAE paper's, untuned; the crawler's three development seeds
# (51-53, experiments/emitters/crawler-*.yaml) came first, these seeds were not looked at.
# A subset of the benchmark's algorithms: the paper's IT&E, sIT&E, site-budget (the safe-ite
# preset's) and the simplest safe baseline, random choice among the map-safe cells.
#   safe-ite experiment --config experiments/emitters/heldout-cma-mae-15k.yaml --out results/emitters-heldout-cma-mae-15k --threads 2
#   scripts/merge_runs.py --algorithms ite,site,site-budget,random-mapsafe --out results/emitters-heldout \
#       cma-mae-15k=results/emitters-heldout-cma-mae-15k map-elites-30k=results/benchmark
# Results: docs/performance.md, "Emitters on the held-out seeds".
maps:
  config: ../../configs/map_icub_crawler_cma_mae.yaml
  seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
  evaluations: 15000
  threshold: per_map        # each map's own calibrated threshold: the median of its elites' safety
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
algorithms: [ite, site, site-budget, random-mapsafe]
replicates: 5
seed: 1
trials: 30
noise: true
safety_measures: []
adapt:
  allow_repeats: false                       # a tried cell is not proposed again
  reference: {speed: 0.0, safety: map_max}   # MO-IT&E's reference: the map's highest safety value
  budget: 2.0                                # site-budget: B = 2 expected unsafe trials (safe-ite.yaml's)
  stop_b: 2                                  # site-stop-b: the same B, counted in unsafe trials
