# safeite::gp: kernels, prior means, Gaussian processes (general and over a fixed candidate set),
# posteriors and maximum-marginal-likelihood hyperparameter fitting. Core + Eigen only, no MuJoCo.
safeite_add_library(NAME gp
  SOURCES kernel.cpp vector_exp.cpp mean.cpp cholesky.cpp gaussian_process.cpp candidate_gp.cpp hyperparameter_fit.cpp
  DEPS safeite::core Eigen3::Eigen)
