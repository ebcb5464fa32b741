# bench_sim: evaluations/s on 1 and 2 threads, share of time inside mj_step, and our physics
# steps/s beside `mujoco-testspeed` on the same model, all in one run (docs/performance.md).
safeite_add_bench(NAME bench_sim SOURCES bench_sim.cpp LIBS safeite::sim)
# bench_physics: the robot file's `physics:` settings against its defaults, interleaved in one run.
safeite_add_bench(NAME bench_physics SOURCES bench_physics.cpp LIBS safeite::sim)
