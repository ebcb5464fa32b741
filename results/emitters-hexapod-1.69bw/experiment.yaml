# Merged by scripts/merge_runs.py (merged_from.json names the sources)
algorithms: [ite@map-elites-50k, site@map-elites-50k, ite@map-elites-25k, site@map-elites-25k,
  ite@cma-mae-25k, site@cma-mae-25k]
damages: [removed_left_front, removed_left_middle, removed_left_rear, removed_right_front,
  removed_right_middle, removed_right_rear, shortened_right_front, locked_left_middle_femur,
  passive_right_rear_tibia, two_legs_removed, combined]
