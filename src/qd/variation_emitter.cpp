#include "safeite/qd/variation_emitter.hpp"

namespace safeite::qd {

VariationEmitter::VariationEmitter(std::size_t batch_size, const VariationConfig& variation,
                                   std::size_t solution_dim)
    : batch_size_(batch_size), variation_(variation), solution_dim_(solution_dim) {}

void VariationEmitter::ask(const Archive& archive, Rng& rng, std::vector<double>* out) {
  const auto& filled = archive.filled_cells();
  for (std::size_t k = 0; k < batch_size_; ++k) {
    std::vector<double>& solution = out[k];
    solution.resize(solution_dim_);
    if (filled.empty()) {
      for (double& x : solution) x = rng.uniform();
      continue;
    }
    const double* parent = archive.solution_data(filled[rng.below(filled.size())]);
    const double* other =
        variation_.needs_second_parent() ? archive.solution_data(filled[rng.below(filled.size())]) : parent;
    variation_.apply(parent, other, solution.data(), solution_dim_, rng);
  }
}

}  // namespace safeite::qd
