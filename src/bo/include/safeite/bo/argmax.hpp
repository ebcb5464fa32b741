#pragma once
// Exhaustive argmax of an acquisition over the finite candidate set (IT&E's choice: Cully et al. 2015
// maximise over every filled cell), with an exclusion mask (cells already tried) and deterministic
// tie-breaking: among equal scores the LOWEST index wins. -inf is a valid score (e.g. log EI where EI = 0);
// NaN is not and throws NumericError naming the candidate.

#include <Eigen/Core>
#include <vector>

namespace safeite::bo {

struct Selection {
  Eigen::Index index = -1;          // chosen candidate
  double score = 0.0;               // its acquisition score (log scale for log acquisitions)
  Eigen::Index num_eligible = 0;    // candidates not excluded (and, in threshold mode, passing it)
  bool threshold_fallback = false;  // threshold mode: no candidate was eligible (see below)
  bool feasibility_only = false;    // constrained EI without a feasible incumbent: score = log PF
};

// excluded: empty (nothing excluded) or one flag per candidate. Throws InvalidArgument if every candidate is
// excluded or the mask has the wrong size.
Selection argmax(const Eigen::VectorXd& scores, const std::vector<bool>& excluded = {});

// Probability-of-feasibility threshold mode: only candidates with PF >= 1 - delta (log_pf >= log(1 - delta))
// and not excluded are eligible; the best score among them wins. If NONE is eligible, the non-excluded
// candidate with the highest PF (the safest) is returned with threshold_fallback = true, so the caller
// can report it. delta in [0, 1].
Selection argmax_with_feasibility_threshold(const Eigen::VectorXd& scores, const Eigen::VectorXd& log_pf,
                                            double delta, const std::vector<bool>& excluded = {});

}  // namespace safeite::bo
