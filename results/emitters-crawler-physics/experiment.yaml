# Merged by scripts/merge_runs.py (merged_from.json names the sources)
algorithms: [ite@map-elites-30k, site@map-elites-30k, ite@pgs10, site@pgs10]
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]
