# The Go1-class quadruped (docs/robot.md, "The quadruped") with three safety constraints at once:
# the summed ground force (safety, BW), the joints' torque share (peak_torque_ratio) and the trunk's
# tilt (max_tilt, deg). 3 CVT maps x 5 damages x 4 algorithms x 10 replicates = 600 adaptations.
#   safe-ite experiment --config experiments/quadruped.yaml --out results/quadruped --threads 2
# Cost: each map of 30,000 evaluations 4.0 min on 2 idle cores, the 600 adaptations 75 s (docs/robot.md).
#
# Thresholds. The map stores one threshold (its safety_threshold: a percentile of one measure), so
# with several safety measures every threshold is given here, absolute, in the order of
# safety_measures (maps.threshold / threshold_percentile refuse more than one measure). Chosen from a
# 3,000-evaluation map (configs/map_quadruped.yaml, seed 1; elites' medians 1.82 BW, 0.93, 17 deg)
# and what they mean on the robot: 1.8 BW; 0.95 = no joint within 5% of its torque limit (1.0 is
# saturation); 15 degrees of roll or pitch. constraint_scale is per constraint, in its own unit.
maps:
  config: ../configs/map_quadruped.yaml
  seeds: [21, 22, 23]   # not seed 1, whose first 3,000 evaluations chose the thresholds below
damages: [locked_front_right_knee, weak_rear_left_hip, shortened_front_left_calf, passive_rear_right_knee,
          combined]
algorithms: [ite, site, site-delta, random-mapsafe]
replicates: 10
seed: 1
trials: 20
noise: true
safety_measures: [safety, peak_torque_ratio, max_tilt]
adapt:
  length_scale: 0.2
  noise: 0.01
  thresholds: [1.8, 0.95, 15.0]         # BW, share of the torque limit, deg
  constraint_scale: [0.25, 0.05, 3.0]   # margin per GP unit: BW, share, deg
  allow_repeats: false                  # a tried cell is not proposed again
  delta: 0.1                            # site-delta: P(all three safe) >= 0.9 for every trial
