adapt:
  algorithm: site-budget
  budget: 2.0
  stopping: {max_trials: 20, ratio_rule: true, alpha: 0.9, max_over: predicted_safe}
