#pragma once
// Standard normal functions, accurate in log space far into the tails: the building blocks of log-EI and
// log-PF (Ament et al. 2023, "Unexpected improvements to expected improvement for Bayesian optimization",
// give the same decomposition of log h).

namespace safeite::bo {

// phi(z) = exp(-z^2/2) / sqrt(2 pi)
double normal_pdf(double z);
// Phi(z)
double normal_cdf(double z);
// log phi(z)
double log_normal_pdf(double z);
// log Phi(z), accurate for z -> -inf (asymptotic Mills-ratio series below -25) and z -> +inf (log1p).
double log_normal_cdf(double z);
// h(z) = phi(z) + z Phi(z) = E[max(Z + z, 0)] for Z ~ N(0, 1): EI = sigma h((mu - f*) / sigma).
double ei_h(double z);
// log h(z), finite wherever h(z) > 0 in exact arithmetic (down to z of about -1e154).
double log_ei_h(double z);

}  // namespace safeite::bo
