#pragma once
// The contact-force picture of a gait: total ground normal force over time with the safety
// statistic and the threshold marked, and the per-limb footfall diagram. Drawn by matplotlib
// (scripts/gait_plot.py), run by the ScriptRunner the caller gives (the CLI's:
// apps/python_scripts.hpp); this library starts no interpreter itself.

#include <optional>
#include <string>

#include "safeite/core/script_runner.hpp"
#include "safeite/render/image.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/step_trace.hpp"

namespace safeite::render {

struct PlotOptions {
  std::optional<double> threshold;  // BW, the map's safety threshold
  std::string title;
  double seconds = 0.0;  // time axis length (s); 0: the trace's
  int width = 900;       // pixels
  int height = 500;
};

// Writes the picture to `png`. Throws IoError (script missing or failing, path unwritable).
void write_gait_plot(const sim::StepTrace& trace, const std::string& png, const PlotOptions& options,
                     const ScriptRunner& scripts);

// Runs `params` once on `robot` with `damage` (no noise; `seconds` <= 0: the robot file's episode)
// and writes its picture to `png`: what `safe-ite eval --plot` does. Returns the episode's result.
sim::EvaluationResult plot_gait(const sim::RobotModel& robot, const sim::Damage& damage,
                                const std::vector<double>& params, double seconds, const std::string& png,
                                PlotOptions options, const ScriptRunner& scripts);

// The picture as pixels, for a strip under a video, with the pixel columns of t = 0 and of the
// end of the time axis (for a moving cursor).
struct PlotStrip {
  Image image;
  double x_start = 0.0;
  double x_end = 0.0;
  double seconds = 0.0;
};
PlotStrip gait_plot_strip(const sim::StepTrace& trace, const PlotOptions& options,
                          const ScriptRunner& scripts);

}  // namespace safeite::render
