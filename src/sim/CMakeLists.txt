# safeite::sim: MuJoCo robots described by YAML + MJCF, the periodic controller, damages, noise,
# single-episode and multi-threaded batch evaluation.
safeite_add_library(NAME sim
  SOURCES robot_model.cpp controller.cpp damage.cpp gap.cpp gap_apply.cpp gap_terrain.cpp noise.cpp evaluation_result.cpp evaluator.cpp
          threaded_evaluator.cpp model_ptr.cpp physics_options.cpp step_trace.cpp
  DEPS safeite::core mujoco::mujoco Threads::Threads)

