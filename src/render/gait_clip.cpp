#include "safeite/render/gait_clip.hpp"

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/render/gait_plot.hpp"

namespace safeite::render {

GaitVideo render_gait_video(const sim::RobotModel& robot, const sim::Damage& damage,
                            const std::vector<double>& params, const GaitVideoRequest& r,
                            const std::string& out) {
  if (r.compare && damage.empty())
    throw InvalidArgument("--compare shows the intact and the damaged robot: give a damage (--damage NAME)");
  GaitVideo video;
  if (r.compare) video.recordings.push_back(record_gait(robot, sim::Damage(), params, r.record));
  video.recordings.push_back(record_gait(robot, damage, params, r.record));
  VideoRequest request;
  request.width = r.width;
  request.height = r.height;
  for (const auto& rec : video.recordings) request.views.push_back(&rec);
  request.footer = r.label;
  request.threshold = r.threshold;
  request.strip = r.strip;
  request.scripts = r.scripts;
  video.stats = write_video(robot, request, out);
  return video;
}

std::string gait_video_text(const GaitVideo& video, const std::string& out) {
  std::string s;
  for (const auto& r : video.recordings) {
    const std::string invalid = r.result.valid ? "" : " (invalid: " + r.result.reason + ")";
    std::string name = r.damage;
    if (name.size() < 28) name.resize(28, ' ');  // the damages' names in one column
    s += name + " speed " + format_fixed(r.result.speed, 3) + " m/s, safety " +
         format_fixed(r.result.safety, 3) + " BW" + invalid + "\n";
  }
  const VideoStats& stats = video.stats;
  return s + "wrote " + out + ": " + std::to_string(stats.frames) + " frame" +
         (stats.frames == 1 ? "" : "s") + ", " + std::to_string(stats.width) + "x" +
         std::to_string(stats.height) + ", " + format_fixed(stats.render_seconds, 1) + " s of rendering\n";
}

Recording write_gait_clip(const sim::RobotModel& robot, const sim::Damage& damage,
                          const std::vector<double>& params, const GaitVideoRequest& r,
                          const std::string& video, const std::string& plot) {
  if (r.scripts == nullptr) throw InvalidArgument("write_gait_clip: the force plot needs a script runner");
  Recording rec = record_gait(robot, damage, params, r.record);
  VideoRequest request;
  request.views = {&rec};
  request.width = r.width;
  request.height = r.height;
  request.threshold = r.threshold;
  request.footer = r.label;
  write_video(robot, request, video);
  PlotOptions options;
  options.threshold = r.threshold;
  options.width = 640;
  options.height = 360;
  options.seconds = rec.seconds;
  options.title = r.label;
  write_gait_plot(rec.trace, plot, options, *r.scripts);
  return rec;
}

}  // namespace safeite::render
