dimensions:
  - {name: a, bins: 2, lower: -0.0, upper: 1}
qd_score_offset: -0.0
