safeite_add_test(NAME test_gp
  SOURCES test_kernel.cpp test_gaussian_process.cpp test_candidate_gp.cpp test_hyperparameter_fit.cpp
  LIBS safeite::gp nlohmann_json::nlohmann_json
  LABELS unit)
