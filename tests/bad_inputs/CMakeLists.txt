# The bad-input catalogue and the crash/resume tests (issue 7): they run the real safe-ite binary.
safeite_add_test(NAME test_bad_inputs SOURCES test_bad_inputs.cpp LIBS safeite::ite safeite::qd LABELS cli)
add_dependencies(test_bad_inputs safe-ite)

safeite_add_test(NAME test_crash_resume SOURCES test_crash_resume.cpp LIBS safeite::ite safeite::qd
  LABELS slow TIMEOUT 900)
add_dependencies(test_crash_resume safe-ite)
