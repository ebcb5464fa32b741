# Issue 27's comparison on the hexapod, "a map that gives the same adaptation outcome with half the
# evaluations": CMA-MAE emitters at half the evaluations.
# The three hexapod presets of experiments/emitters/ differ only in their maps (map config and
# budget); the same fresh map seeds (51-53, used by no other preset and by no choice: the emitters'
# settings are the CMA-MAE paper's, untuned), damages, algorithms, replicates and adapt block
# (experiments/hexapod.yaml's).
#   safe-ite experiment --config experiments/emitters/hexapod-cma-mae-25k.yaml --out results/emitters-hexapod-cma-mae-25k --threads 2
maps:
  config: ../../configs/map_hexapod_cma_mae.yaml
  seeds: [51, 52, 53]
  evaluations: 25000
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front,
          removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur,
          passive_right_rear_tibia, two_legs_removed, combined]
algorithms: [ite, site]
replicates: 10
seed: 1
trials: 20
noise: true
safety_measures: []
adapt:
  kernel: matern52      # [ite] Matern 5/2
  length_scale: 0.4     # [ite] l = 0.4
  noise: 0.001          # [ite] 0.001
  kappa: 0.05           # [ite] UCB's kappa
  allow_repeats: true   # [ite] the acquisition is maximised over every filled cell
  stopping: {ratio_rule: true, alpha: 0.9}   # [ite] stop once the best trial reaches 0.9 x the highest predicted speed
                        # [ours] safe algorithms: best safe trial vs the cells predicted safe (max_over: predicted_safe, the default)
  budget: 2.0           # site-budget: 2 unsafe trials expected over the run
