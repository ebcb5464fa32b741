# One trial of a safe-ite adaptation (revalidation == 0), or one re-run of the recommended gait
# (revalidation == k of reruns). safe-ite publishes it on /safe_ite/trial_request (DDS topic
# rt/safe_ite/trial_request), reliable and transient-local; answer with a TrialResult on
# /safe_ite/trial_result carrying the same run_id, trial and revalidation. docs/ros2.md.
string run_id          # one per adaptation session
int32 trial            # from 1; a re-run carries the number of the gait's trial
int32 revalidation     # 0: a trial; k >= 1: re-run k of the recommended gait
int32 reruns           # how many re-runs the session asks for (0 for a trial)
int64 cell             # the map cell of the elite
float64[] params       # the controller's parameters, each in [0, 1]
float64[] descriptor   # the elite's behavior descriptor in the map
string damage          # the run's --damage label (may be empty)
