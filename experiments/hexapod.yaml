# The second robot: the IT&E hexapod of Cully et al. (Nature 2015), from files only (docs/robot.md).
# 3 CVT maps (10,000 centroids over the 6 duty factors and the safety measure) x 11 damages x
# 4 algorithms x 20 replicates = 2,640 adaptations, with IT&E's stop rule.
#   safe-ite experiment --config experiments/hexapod.yaml --out results/hexapod --threads 2
#   scripts/hexapod_md.py results/hexapod        # docs/results-hexapod.md
# Cost: the maps dominate. Each has 50,000 evaluations here (about 12 min on 2 idle cores at
# 29 CPU-ms per 5 s episode, docs/performance.md), half of configs/map_hexapod.yaml's 100,000, so that
# the preset runs in one sitting on 2 cores; the runs stop early, most within 20 trials.
#
# [ite] Cully et al. 2015 and its code; [ours] a choice the sources leave open.
maps:
  config: ../configs/map_hexapod.yaml   # [ours] CVT archive; [ite] used a 5^6 grid and 40M evaluations
  seeds: [1, 2, 3]
  evaluations: 50000    # [ours] per map (configs/map_hexapod.yaml: 100,000); [ite] 40M on a cluster
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front,
          removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur,
          passive_right_rear_tibia, two_legs_removed, combined]
algorithms: [ite, site, site-delta, site-budget]
replicates: 20
seed: 1
trials: 20              # [ite] at most 20 trials
noise: true             # the robot file's per-trial noise
safety_measures: []     # the map's safety measure (95th percentile of the summed ground force, BW)
adapt:
  kernel: matern52      # [ite] Matern 5/2
  length_scale: 0.4     # [ite] l = 0.4
  noise: 0.001          # [ite] 0.001
  kappa: 0.05           # [ite] UCB's kappa
  allow_repeats: true   # [ite] the acquisition is maximised over every filled cell
  stopping: {ratio_rule: true, alpha: 0.9}   # [ite] stop once the best trial reaches 0.9 x the highest predicted speed
                        # [ours] safe algorithms: best safe trial vs the cells predicted safe (max_over: predicted_safe, the default)
  budget: 2.0           # site-budget: 2 unsafe trials expected over the run
