#include "safeite/sim/model_ptr.hpp"

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::sim {

namespace {
void delete_model(mjModel* m) { mj_deleteModel(m); }
}  // namespace

std::shared_ptr<mjModel> load_mjcf(const std::string& path) {
  if (!io::file_exists(path)) throw ConfigError(path + ": MJCF model file not found");
  char error[1024] = {0};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw ConfigError(path + ": MuJoCo cannot compile the model: " + error);
  return std::shared_ptr<mjModel>(m, delete_model);
}

std::shared_ptr<mjModel> copy_model(const mjModel& model) {
  mjModel* m = mj_copyModel(nullptr, &model);
  if (m == nullptr) throw NumericError("mj_copyModel failed (out of memory?)");
  return std::shared_ptr<mjModel>(m, delete_model);
}

DataPtr make_data(const mjModel& model) {
  mjData* d = mj_makeData(&model);
  if (d == nullptr) throw NumericError("mj_makeData failed (out of memory?)");
  return DataPtr(d);
}

}  // namespace safeite::sim
