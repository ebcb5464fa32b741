#pragma once
// Today's MAP-Elites as an emitter (Mouret & Clune 2015; iso+line-dd by default, Vassiliades &
// Mouret 2018): each solution varies a uniformly chosen elite (and a second one for iso+line-dd),
// or is uniformly random while the archive is empty. Its draws are exactly those MapElites made
// before emitters existed, so a config without `emitters:` builds the same map bit for bit.

#include "safeite/qd/emitter.hpp"

namespace safeite::qd {

class VariationEmitter : public Emitter {
 public:
  VariationEmitter(std::size_t batch_size, const VariationConfig& variation, std::size_t solution_dim);
  std::size_t batch_size() const override { return batch_size_; }
  void ask(const Archive& archive, Rng& rng, std::vector<double>* out) override;
  void tell(const Archive&, Rng&, const std::vector<double>*, const EmitterFeedback*) override {}

 private:
  std::size_t batch_size_;
  Variation variation_;
  std::size_t solution_dim_;
};

}  // namespace safeite::qd
