#pragma once
// Owning handles for MuJoCo's C structs. An mjModel is shared read-only by
// every worker (std::shared_ptr<const mjModel>); each worker owns its mjData.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace safeite::sim {

using ModelPtr = std::shared_ptr<const mjModel>;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles an MJCF file; throws ConfigError "<path>: <MuJoCo's message>" on failure.
std::shared_ptr<mjModel> load_mjcf(const std::string& path);
// A deep copy of `model` that the caller may modify (damages, friction noise).
std::shared_ptr<mjModel> copy_model(const mjModel& model);
// A fresh mjData for `model`.
DataPtr make_data(const mjModel& model);

}  // namespace safeite::sim
