# experiments/hexapod-nature.yaml with its maps filled by 15 CMA-MAE emitters instead of
# MAP-Elites' variation (configs/map_hexapod_nature_cma_mae.yaml): the same 5^6 grid, measures,
# random start, GP, stop rule, damages and seeds. Cully et al. compared IT&E on maps whose fast
# gaits are spread over the grid (40M evaluations); at 100,000 evaluations MAP-Elites' best elite
# walks 62% of the hand-written tripod and CMA-MAE's 91% (docs/performance.md, "Cully's grid"). A
# map that passes the tripod is what IT&E's trial count needs, however it was filled; the faithful
# preset keeps MAP-Elites and runs on as a long build.
#   safe-ite experiment --config experiments/hexapod-nature-cma-mae.yaml --out results/hexapod-nature-cma-mae --maps-only --resume
#   safe-ite experiment --config experiments/hexapod-nature-cma-mae.yaml --out results/hexapod-nature-cma-mae --resume
# Each map checkpoints every 20,000 evaluations (about 50 min per map on 2 idle cores).
# [ite] Cully et al. 2015 and its code (resibots/ite, limbo); [ours] a choice the sources leave open.
maps:
  config: ../configs/map_hexapod_nature_cma_mae.yaml
  seeds: [1, 2, 3]        # [ours] 3 maps; [ite] 8 maps of 40M evaluations each
  evaluations: 300000     # [ours] CMA-MAE reached 91% of the tripod by 100,000; [ite] 40M
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front,
          removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur,
          passive_right_rear_tibia, two_legs_removed, combined]
algorithms: [ite]
replicates: 20
seed: 1
trials: 20              # [ite] at most 20 trials
noise: true             # the robot file's per-trial noise
safety_measures: []     # unused by IT&E (the map's safety measure; the runs still record it)
adapt:
  kernel: matern52      # [ite] Matern 5/2
  length_scale: 0.4     # [ite] l = 0.4 over the 6 duty factors in [0, 1]
  signal_variance: 1.0  # [ite] sigma^2 = 1, in metres
  noise: 0.001          # [ite] 0.001
  speed_scale: 0.2      # [ite] unnormalised distance: speed / 0.2 = metres walked in the 5 s episode
  kappa: 0.05           # [ite] UCB's kappa
  allow_repeats: true   # [ite] the acquisition is maximised over every filled cell
  stopping: {ratio_rule: true, alpha: 0.9}   # [ite] stop once the best trial reaches 0.9 x the highest predicted
