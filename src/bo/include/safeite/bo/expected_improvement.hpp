#pragma once
// Expected improvement for maximisation (Mockus 1978; Jones et al. 1998):
//   EI(x) = E[max(f(x) - f*, 0)] = sigma h(z),  z = (mu - f*) / sigma,  h(z) = phi(z) + z Phi(z),
// with f* the incumbent (the best observation; for constrained problems use constrained_ei.hpp, whose
// incumbent is the best FEASIBLE observation). sigma = 0 gives max(mu - f*, 0) exactly.
// log_expected_improvement() stays finite and ordered where EI itself underflows to 0
// (Ament et al. 2023); it is -inf only where EI is exactly 0 (sigma = 0 and mu <= f*).

#include <Eigen/Core>

#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

Eigen::VectorXd expected_improvement(const gp::Posterior& posterior, double incumbent);
Eigen::VectorXd log_expected_improvement(const gp::Posterior& posterior, double incumbent);

// Single-point versions (mean mu, standard deviation sigma >= 0).
double expected_improvement(double mu, double sigma, double incumbent);
double log_expected_improvement(double mu, double sigma, double incumbent);

}  // namespace safeite::bo
