# Merged by scripts/merge_runs.py (merged_from.json names the sources)
algorithms: [ite@map-elites-30k, site@map-elites-30k, ite@map-elites-15k, site@map-elites-15k,
  ite@cma-mae-15k, site@cma-mae-15k]
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
