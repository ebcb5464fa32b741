safeite_add_test(NAME test_bo
  SOURCES test_normal.cpp test_expected_improvement.cpp test_constrained_ei.cpp test_argmax.cpp test_ehvi.cpp
  LIBS safeite::bo nlohmann_json::nlohmann_json
  LABELS unit)
