// A terrain of small steps for gap profiles (gap_terrain.hpp). MuJoCo 2.2.2 cannot add a heightfield
// to a compiled model, so the robot's MJCF text is compiled again, from memory, with one: its ground
// geom keeps its name, place and contact settings and becomes the heightfield, so every geom, body
// and joint keeps its index and the robot file's names still hold.
#include "gap_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/range.hpp"
#include "safeite/core/rng.hpp"

namespace safeite::sim::detail {

namespace {

// The heightfield covers [-kHalfSize, kHalfSize]^2 m around the ground geom: an episode of an hour at
// the robots' validity speed limit would leave it, a gait of a few minutes does not.
constexpr double kHalfSize = 10.0;
constexpr int kSamplesPerMetre = 40;  // 2.5 cm: a step's edge is one sample wide
constexpr double kBaseDepth = 0.05;   // m of heightfield below its surface (MuJoCo's "base")
// A geom on a heightfield makes a contact per prism it touches, several where a plane made one: the
// buffers that mj_makeData sizes from the model grow so that no contact is dropped.
constexpr int kMinContacts = 400;
constexpr int kMinConstraintRows = 2400;  // 4 pyramid edges per contact (condim 3) and the joint limits

struct Deleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

std::string with_heightfield(std::string xml, const std::string& ground, const GapProfile::Steps& steps,
                             const std::string& where) {
  const std::size_t name = xml.find("name=\"" + ground + "\"");
  const std::size_t open = name == std::string::npos ? name : xml.rfind("<geom", name);
  const std::size_t close = open == std::string::npos ? open : xml.find('>', name);
  const std::size_t plane = open == std::string::npos ? open : xml.find("type=\"plane\"", open);
  if (plane == std::string::npos || plane > close) {
    throw ConfigError(where + ": terrain.steps needs the ground geom '" + ground +
                      "' to be written <geom name=\"" + ground + "\" type=\"plane\" ...> in the MJCF");
  }
  xml.replace(plane, std::strlen("type=\"plane\""),
              std::string("type=\"hfield\" hfield=\"") + kStepsHeightfield + "\"");
  const std::size_t root = xml.find('>', xml.find("<mujoco"));
  const int n = static_cast<int>(2 * kHalfSize * kSamplesPerMetre) + 1;
  const std::string asset = "<asset><hfield name=\"" + std::string(kStepsHeightfield) + "\" nrow=\"" +
                            std::to_string(n) + "\" ncol=\"" + std::to_string(n) + "\" size=\"" +
                            std::to_string(kHalfSize) + " " + std::to_string(kHalfSize) + " " +
                            exact_text(steps.height.value()) + " " + std::to_string(kBaseDepth) +
                            "\"/></asset>";
  return xml.insert(root + 1, asset);
}

}  // namespace

std::shared_ptr<mjModel> compile_with_steps(const RobotModel& robot, const GapProfile::Steps& steps,
                                            const std::string& where) {
  const RobotConfig& c = robot.config();
  const std::string xml = with_heightfield(io::read_file(c.model_file), c.ground_geoms.front(), steps, where);
  std::unique_ptr<mjVFS, Deleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* file = "safeite_gap_terrain.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw IoError(where + ": cannot hold the model in MuJoCo's virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  char error[1024] = {0};
  // The experiment's runs make their models on several threads, and MuJoCo's XML loader keeps the
  // last parsed model in a global (mj_saveLastXML): one compile at a time.
  static std::mutex compile;
  mjModel* m = nullptr;
  {
    const std::lock_guard<std::mutex> lock(compile);
    m = mj_loadXML(file, vfs.get(), error, sizeof error);
  }
  if (m == nullptr)
    throw ConfigError(where + ": " + c.model_file + " with a heightfield ground does not compile: " + error);
  m->nconmax = std::max(m->nconmax, kMinContacts);
  m->njmax = std::max(m->njmax, kMinConstraintRows);
  return std::shared_ptr<mjModel>(m, [](mjModel* p) { mj_deleteModel(p); });
}

void fill_steps(mjModel& m, const GapProfile::Steps& steps) {
  const int h = mj_name2id(&m, mjOBJ_HFIELD, kStepsHeightfield);
  if (h < 0) throw InvalidArgument("terrain.steps: the model has no step heightfield (compile_with_steps)");
  const int nrow = m.hfield_nrow[h], ncol = m.hfield_ncol[h];
  const double spacing = 2 * m.hfield_size[4 * h] / (ncol - 1);
  const auto per_step = std::max(1L, std::lround(steps.width.value() / spacing));
  const Rng rng(static_cast<std::uint64_t>(steps.seed.value()));
  float* data = m.hfield_data + m.hfield_adr[h];
  for (int r = 0; r < nrow; ++r) {
    for (int col = 0; col < ncol; ++col) {
      // one height per square of per_step x per_step samples, from the square's own stream
      const auto sr = static_cast<std::uint64_t>(r / per_step),
                 sc = static_cast<std::uint64_t>(col / per_step);
      data[r * ncol + col] = static_cast<float>(rng.split(sr * 1000003u + sc).uniform());
    }
  }
}

}  // namespace safeite::sim::detail
