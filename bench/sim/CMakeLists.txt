# bench_sim: evaluations/s on 1 and 2 threads, share of time inside mj_step, and our physics
# steps/s beside `mujoco-testspeed` on the same model, all in one run (docs/performance.md).
safeite_add_bench(NAME bench_sim SOURCES bench_sim.cpp LIBS safeite::sim)
