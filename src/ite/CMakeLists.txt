# safeite::ite_robot, the robot-facing half of the adaptation: the robot interface and its bridge
# (a core::ChildProcess or a socket, the line channel, the protocol) and manual implementations, trial records and trial logs.
# Independent of the GP code and of MuJoCo on purpose (a real robot needs neither).
safeite_add_library(NAME ite_robot
  SOURCES
    robot.cpp
    protocol.cpp
    line_channel.cpp
    bridge_robot.cpp
    manual_robot.cpp
    trial_record.cpp
    trial_log.cpp
    trial_log_reader.cpp
  DEPS safeite::core)

# safeite::ite, the adaptation algorithms (ask/tell over a map prior) with their configs, stopping
# rules and summaries: GP and acquisition code on top of the robot-facing half. No MuJoCo either.
# Each algorithm is one selection rule in rules/, registered by name (algorithm_registry.hpp).
safeite_add_library(NAME ite
  SOURCES
    adapter.cpp
    adapt_config.cpp
    adapt_config_io.cpp
    algorithm_registry.cpp
    algorithm_listing.cpp
    rules/builtin.cpp
    rules/constrained.cpp
    rules/ite.cpp
    rules/moite.cpp
    rules/site.cpp
    rules/site_delta.cpp
    rules/site_budget.cpp
    rules/safeopt.cpp
    rules/map_safe.cpp
    rules/random_mapsafe.cpp
    rules/greedy_mapsafe.cpp
    rules/ucb_mapsafe.cpp
    rules/site_priors.cpp
    rules/site_stop_b.cpp
    rules/cbo.cpp
    rules/site_multi.cpp
    map_prior.cpp
    stopping.cpp
    summary.cpp
    revalidation.cpp
  DEPS safeite::ite_robot safeite::gp safeite::bo safeite::qd)
