# Robot-facing half of the adaptation: the robot interface and its bridge and
# manual implementations, trial logs, stopping rules and summaries. Independent
# of the GP code and of MuJoCo on purpose (a real robot needs neither).
safeite_add_library(NAME ite
  SOURCES
    robot.cpp
    protocol.cpp
    line_channel.cpp
    child_process.cpp
    bridge_robot.cpp
    manual_robot.cpp
    trial_record.cpp
    trial_log.cpp
    stopping.cpp
    summary.cpp
  DEPS safeite::core)

# The adaptation algorithms (ask/tell over a map prior): GP and acquisition code on top of the
# robot-facing pieces above.
target_sources(safeite_ite PRIVATE adapter.cpp adapt_config.cpp map_prior.cpp)
target_link_libraries(safeite_ite PUBLIC safeite::gp safeite::bo safeite::qd)
