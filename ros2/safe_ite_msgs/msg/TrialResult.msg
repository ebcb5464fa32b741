# What one trial measured, answering the TrialRequest with the same run_id, trial and
# revalidation. ok false: the robot could not run it (operator abort, fault); message says why.
string run_id
int32 trial
int32 revalidation
float64 speed          # m/s, forward
float64[] safety       # one value per safety measure of the map, in its order (BW for forces)
bool ok
string message
string robot           # the robot's name, for safe-ite's logs (may be empty)
