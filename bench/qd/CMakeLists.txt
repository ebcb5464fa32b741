safeite_add_bench(NAME bench_qd SOURCES bench_qd.cpp LIBS safeite::qd)
# The planar-arm comparison of docs/performance.md ("Emitters"): a table, not a timing.
add_executable(qd_emitter_curves emitter_curves.cpp)
target_link_libraries(qd_emitter_curves PRIVATE safeite::qd safeite::options)
