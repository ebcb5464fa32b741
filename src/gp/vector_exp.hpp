#pragma once
// Internal: exp over an array, vectorised with SSE2 (the x86-64 baseline, so no -march flag is needed).
// Eigen's own exp is slow without SSE4.1, and the kernel row (one exp per candidate per observation) is a
// large share of an adaptation iteration. Cody-Waite reduction x = k ln2 + r, |r| <= ln2/2, then the
// degree-13 Taylor polynomial of exp(r) by Estrin's scheme and 2^k built in the exponent bits.
// Accuracy: within 2 ulp of std::exp for x >= -708; exactly 0 below (where exp(x) < 3.3e-308), +inf-free
// (clamped at 709). Used for every kernel evaluation, so GaussianProcess and CandidateGp agree bit for bit
// on kernel values.

#include <cstddef>

namespace safeite::gp::detail {

void exp_in_place(double* x, std::size_t n);

}  // namespace safeite::gp::detail
