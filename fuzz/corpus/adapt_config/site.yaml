adapt:
  algorithm: site
  length_scale: 0.1
  noise: 0.01
  constraint_scale: [0.25, 0.5]
  thresholds: [1.5, 2.0]
  stopping: {max_trials: 30, ratio_rule: true, alpha: 0.9}
