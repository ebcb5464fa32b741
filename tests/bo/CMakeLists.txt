safeite_add_test(NAME test_bo
  SOURCES test_normal.cpp test_expected_improvement.cpp test_constrained_ei.cpp test_argmax.cpp test_ehvi.cpp
          test_risk_budget.cpp test_safeopt.cpp
  LIBS safeite::bo nlohmann_json::nlohmann_json
  LABELS unit)
