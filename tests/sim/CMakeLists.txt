safeite_add_test(NAME test_sim
  SOURCES test_robot_model.cpp test_physics_options.cpp test_controller.cpp test_evaluator.cpp test_damage.cpp test_gap.cpp test_second_robot.cpp test_step_trace.cpp test_hexapod.cpp
    test_quadruped.cpp test_safety_measures.cpp
  LIBS safeite::sim LABELS sim)
# The threaded batch evaluator, also run under ThreadSanitizer (label `threads`, scripts/sanitize tsan).
safeite_add_test(NAME test_sim_batch SOURCES test_threaded_evaluator.cpp LIBS safeite::sim LABELS threads)
