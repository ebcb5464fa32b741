#include <iostream>

#include "safeite/core/version.hpp"
#include "safeite/gp/kernel.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/sim/robot_model.hpp"
int main() {
  safeite::ite::AdaptConfig c;
  auto k = safeite::gp::Kernel::squared_exponential(c.length_scale);
  std::cout << "safe-ite " << safeite::kVersion << " kernel l=" << k.length_scales()(0) << " replicate seed "
            << safeite::pipeline::replicate_seed(1, 2, 3) << "\n";
}
