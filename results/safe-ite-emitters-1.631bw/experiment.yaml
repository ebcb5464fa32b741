# Merged by scripts/merge_runs.py (merged_from.json names the sources)
algorithms: [ite@cma-mae-15k, moite@cma-mae-15k, site@cma-mae-15k, site-delta@cma-mae-15k,
  site-budget@cma-mae-15k, safeopt@cma-mae-15k, ite@map-elites-30k, moite@map-elites-30k,
  site@map-elites-30k, site-delta@map-elites-30k, site-budget@map-elites-30k, safeopt@map-elites-30k]
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
