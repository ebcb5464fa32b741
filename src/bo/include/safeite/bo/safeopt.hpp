#pragma once
// SafeOpt over a finite candidate set (Sui et al. 2015, "Safe exploration for optimization with Gaussian
// processes"; Berkenkamp et al. 2016, "Bayesian optimization with safety constraints", the GP-only variant
// without a Lipschitz constant, as in their `safeopt` library). With l = mu - beta sigma and
// u = mu + beta sigma of each GP (in its own units; constraints c_i >= 0 are safe):
//   safe set    S = {x : l_i(x) >= 0 for every constraint i}           (seeded by the map-prior GPs: at the
//                   start, the cells the map calls safe by more than beta prior sigmas)
//   maximisers  M = {x in S : u_f(x) >= max_{x' in S} l_f(x')}        (could be the best safe cell)
//   expanders   G = {x in S : after a hypothetical observation u_i(x) at x in every constraint GP, some
//                   x' outside S has l_i(x') >= 0 for every i}         (could enlarge S)
//   next        argmax over (G u M) \ excluded of the width w(x) = max over all GPs of u - l = 2 beta sigma
//               (ties: the higher u_f, then the lower index).
// The safe set is recomputed from the current posterior every trial (no intersection with earlier
// confidence intervals): under damage the map prior is biased, and an interval intersected with the
// prior's would keep a cell safe after the robot showed it is not.
// Expanders are tested lazily, widest first, only while wider than the best maximiser (as the safeopt
// library does): the first one found is the choice.

#include <Eigen/Core>
#include <vector>

#include "safeite/bo/argmax.hpp"
#include "safeite/gp/candidate_gp.hpp"
#include "safeite/gp/posterior.hpp"

namespace safeite::bo {

struct SafeOptSelection {
  Selection selection;              // index, score = width w(x) (GP units); threshold_fallback: S was empty
  Eigen::Index safe_set_size = 0;   // |S| (tried cells included)
  Eigen::Index num_maximisers = 0;  // |M \ excluded|
  bool expander = false;            // the choice is an expander wider than every maximiser
};

// S as flags, one per candidate. beta > 0.
std::vector<bool> safe_set(const std::vector<const gp::Posterior*>& constraints, double beta);
// M as flags (subset of `safe`).
std::vector<bool> maximisers(const gp::Posterior& objective, const std::vector<bool>& safe, double beta);
// Whether candidate x is an expander of `safe` (see above). O(m (n + d) N).
bool is_expander(Eigen::Index x, const std::vector<const gp::CandidateGp*>& constraints,
                 const std::vector<bool>& safe, double beta);

// The whole step. If no non-excluded candidate is safe, the non-excluded one with the highest worst lower
// bound min_i l_i(x) is returned with threshold_fallback = true. Throws InvalidArgument if every candidate
// is excluded, beta is not > 0, or sizes disagree.
SafeOptSelection select_safeopt(const gp::CandidateGp& objective,
                                const std::vector<const gp::CandidateGp*>& constraints, double beta,
                                const std::vector<bool>& excluded = {});

}  // namespace safeite::bo
