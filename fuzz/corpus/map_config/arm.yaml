dimensions:
  - {name: x, bins: 64, lower: -1, upper: 1}
  - {name: y, bins: 64, lower: -1, upper: 1}
measures: [speed]
replacement: {rule: epsilon_centre, epsilon: 0.01}
qd_score_offset: 0
