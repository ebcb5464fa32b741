# safeite::ite_robot, the robot-facing half of the adaptation: the robot interface and its bridge
# (child process, line channel, protocol) and manual implementations, trial records and trial logs.
# Independent of the GP code and of MuJoCo on purpose (a real robot needs neither).
safeite_add_library(NAME ite_robot
  SOURCES
    robot.cpp
    protocol.cpp
    line_channel.cpp
    child_process.cpp
    bridge_robot.cpp
    manual_robot.cpp
    trial_record.cpp
    trial_log.cpp
    trial_log_reader.cpp
  DEPS safeite::core)

# safeite::ite, the adaptation algorithms (ask/tell over a map prior) with their configs, stopping
# rules and summaries: GP and acquisition code on top of the robot-facing half. No MuJoCo either.
safeite_add_library(NAME ite
  SOURCES
    adapter.cpp
    adapt_config.cpp
    map_prior.cpp
    stopping.cpp
    summary.cpp
  DEPS safeite::ite_robot safeite::gp safeite::bo safeite::qd)
