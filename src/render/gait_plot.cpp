#include "safeite/render/gait_plot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/render/recording.hpp"

namespace safeite::render {

namespace {

namespace fs = std::filesystem;

constexpr const char* kScript = "gait_plot.py";

void run_script(const ScriptRunner& scripts, std::vector<std::string> args) {
  scripts.run({kScript, std::move(args), {}, {"python3-matplotlib"}});
}

// A private temporary folder, removed with everything in it.
struct TempDir {
  std::string path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "safe-ite-plot.XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw IoError("cannot create a temporary folder in " + pattern);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string trace_file(const TempDir& dir, const sim::StepTrace& trace, const PlotOptions& o) {
  if (trace.steps() == 0) throw InvalidArgument("gait plot: the episode has no measured step to plot");
  nlohmann::json j = trace.to_json();
  j["threshold"] = o.threshold ? nlohmann::json(*o.threshold) : nlohmann::json(nullptr);
  j["title"] = o.title;
  j["seconds"] = o.seconds;
  j["width"] = o.width;
  j["height"] = o.height;
  const std::string path = dir.path + "/trace.json";
  io::atomic_write_file(path, j.dump());
  return path;
}

}  // namespace

void write_gait_plot(const sim::StepTrace& trace, const std::string& png, const PlotOptions& options,
                     const ScriptRunner& scripts) {
  scripts.find(kScript);  // fail before anything else
  TempDir dir;
  const std::string tmp = dir.path + "/plot.png";
  run_script(scripts, {trace_file(dir, trace, options), tmp});
  io::atomic_write_file(png, io::read_file(tmp));
}

sim::EvaluationResult plot_gait(const sim::RobotModel& robot, const sim::Damage& damage,
                                const std::vector<double>& params, double seconds, const std::string& png,
                                PlotOptions options, const ScriptRunner& scripts) {
  scripts.find(kScript);
  const Recording rec = record_gait(robot, damage, params, {seconds, 1.0});
  if (options.title.empty()) {
    options.title = rec.damage + ": speed " + format_fixed(rec.result.speed, 3) + " m/s, safety " +
                    format_fixed(rec.result.safety, 2) + " BW" + (rec.result.valid ? "" : " (invalid)");
  }
  if (options.seconds <= 0) options.seconds = rec.seconds;
  write_gait_plot(rec.trace, png, options, scripts);
  return rec.result;
}

PlotStrip gait_plot_strip(const sim::StepTrace& trace, const PlotOptions& options,
                          const ScriptRunner& scripts) {
  TempDir dir;
  const std::string raw = dir.path + "/plot.rgb";
  run_script(scripts, {trace_file(dir, trace, options), "--raw", raw});
  const auto layout = nlohmann::json::parse(io::read_file(raw + ".json"));
  PlotStrip strip;
  strip.image = Image(layout.at("width").get<int>(), layout.at("height").get<int>());
  const std::string bytes = io::read_file(raw);
  if (bytes.size() != strip.image.rgb.size())
    throw IoError(raw + ": the plot has the wrong number of pixels");
  std::copy(bytes.begin(), bytes.end(), strip.image.rgb.begin());
  strip.x_start = layout.at("x_start").get<double>();
  strip.x_end = layout.at("x_end").get<double>();
  strip.seconds = layout.at("seconds").get<double>();
  return strip;
}

}  // namespace safeite::render
