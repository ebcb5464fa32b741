// `safe-ite render`: a video (MP4, GIF) or still (PNG) of one gait, rendered headless (EGL,
// software OpenGL) and encoded by ffmpeg; docs/rendering.md.
//
//   safe-ite render --map map.h5 --best --out best.mp4
//   safe-ite render --log run.jsonl --best-safe --compare --strip --out run.gif
//   safe-ite render --params 0.5,... --damage locked_hip --out still.png --seconds 2

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "command.hpp"
#include "gait_source.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/render/gait_plot.hpp"
#include "safeite/render/gait_video.hpp"
#include "safeite/render/recording.hpp"
#include "safeite/sim/damage.hpp"

namespace {

using namespace safeite;

struct RenderOptions {
  app::GaitSourceOptions source;
  std::string out = "gait.mp4";
  double seconds = 0.0;
  double fps = 30.0;
  std::string size = "640x480";
  bool compare = false;
  bool strip = false;
  bool quiet = false;
};

void run_render(const RenderOptions& o) {
  render::VideoRequest request;
  render::parse_size(o.size, "--size", request.width, request.height);
  const app::Gait gait = app::resolve_gait(o.source);
  const sim::Damage damage = sim::Damage::named(gait.robot, gait.damage);
  if (o.compare && damage.empty())
    throw InvalidArgument("--compare shows the intact and the damaged robot: give a damage (--damage NAME)");
  const render::RecordOptions record{o.seconds > 0 ? o.seconds : gait.seconds, o.fps};
  std::vector<render::Recording> recordings;
  if (o.compare) recordings.push_back(render::record_gait(gait.robot, sim::Damage(), gait.params, record));
  recordings.push_back(render::record_gait(gait.robot, damage, gait.params, record));
  for (const auto& r : recordings) request.views.push_back(&r);
  request.footer = gait.label;
  request.threshold = gait.threshold;
  request.strip = o.strip;
  const render::VideoStats stats = render::write_video(gait.robot, request, o.out);
  if (o.quiet) return;
  for (const auto& r : recordings) {
    std::printf("%-28s speed %.3f m/s, safety %.3f BW%s\n", r.damage.c_str(), r.result.speed, r.result.safety,
                r.result.valid ? "" : (" (invalid: " + r.result.reason + ")").c_str());
  }
  std::printf("wrote %s: %zu frame%s, %dx%d, %.1f s of rendering\n", o.out.c_str(), stats.frames,
              stats.frames == 1 ? "" : "s", stats.width, stats.height, stats.render_seconds);
}

void setup_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render one gait to a video or still, with no display and no GPU (EGL + Mesa software OpenGL,\n"
      "ffmpeg for MP4/GIF). The camera tracks the torso; the overlay shows time, speed so far and the\n"
      "safety measure against the map's threshold. Gait: --params, --map MAP --cell N|--best, or\n"
      "--log LOG --trial K|--best-safe, or --reference. docs/rendering.md.");
  app::add_gait_source_options(*cmd, o->source);
  cmd->add_option("--out", o->out, "Output file: .mp4, .gif, or .png (one still: the last frame)")
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds,
                  "Episode length in s (default: the map's or log's, else the robot file's)")
      ->check(app::kPositive);
  cmd->add_option("--fps", o->fps, "Frames per second")->check(app::kPositive)->capture_default_str();
  cmd->add_option("--size", o->size, "Size of each view, WIDTHxHEIGHT pixels")->capture_default_str();
  cmd->add_flag("--compare", o->compare, "The intact and the damaged robot side by side, same controller");
  cmd->add_flag("--strip", o->strip,
                "Add the contact-force and footfall plot under each view (scripts/gait_plot.py)");
  cmd->add_flag("--quiet", o->quiet, "Print nothing");
  cmd->callback([o] { run_render(*o); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 55, setup_render);

// `safe-ite videos DIR`: per damage of an experiment folder, a short clip of sIT&E's best safe gait
// and of IT&E's best (fastest) gait, each beside its force plot, in DIR/videos/ with an index
// (index.md, index.json) that scripts/results_md.py links from the results page.
namespace {

struct VideosOptions {
  std::string dir;
  std::string format = "gif";
  std::string size = "320x240";
  double fps = 10.0;
  double seconds = 0.0;
};

struct Pick {
  std::string log;
  int trial = 0;
  double speed = 0.0;
  bool safe = false;
};

// The fastest trial over every log of DIR/logs/<damage>/<algorithm>/ (only safe ones if `safe_only`).
std::optional<Pick> fastest(const std::filesystem::path& folder, bool safe_only) {
  std::optional<Pick> best;
  if (!std::filesystem::is_directory(folder)) return best;
  std::vector<std::filesystem::path> logs;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".jsonl") logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  for (const auto& path : logs) {
    for (const ite::TrialRecord& t : ite::read_trial_log(path.string()).trials) {
      if (!t.ok || (safe_only && !t.safe)) continue;
      if (!best || t.speed > best->speed) best = Pick{path.string(), t.trial, t.speed, t.safe};
    }
  }
  return best;
}

nlohmann::json render_pick(const VideosOptions& o, const Pick& pick, const std::string& stem, int w, int h) {
  app::GaitSourceOptions source;
  source.log = pick.log;
  source.trial = pick.trial;
  const app::Gait gait = app::resolve_gait(source);
  const render::Recording rec =
      render::record_gait(gait.robot, sim::Damage::named(gait.robot, gait.damage), gait.params,
                          {o.seconds > 0 ? o.seconds : gait.seconds, o.fps});
  const std::string folder = o.dir + "/videos/";
  render::VideoRequest request;
  request.views = {&rec};
  request.width = w;
  request.height = h;
  request.threshold = gait.threshold;
  request.footer = gait.label;
  render::write_video(gait.robot, request, folder + stem + "." + o.format);
  render::PlotOptions plot;
  plot.threshold = gait.threshold;
  plot.width = 640;
  plot.height = 360;
  plot.seconds = rec.seconds;
  plot.title = gait.label;
  render::write_gait_plot(rec.trace, folder + stem + "_force.png", plot);
  nlohmann::json j = {{"video", stem + "." + o.format},
                      {"plot", stem + "_force.png"},
                      {"log", pick.log},
                      {"trial", pick.trial},
                      {"logged_speed", pick.speed},
                      {"logged_safe", pick.safe},
                      {"speed", rec.result.speed},
                      {"safety", rec.result.safety},
                      {"label", gait.label}};
  j["threshold"] = gait.threshold ? nlohmann::json(*gait.threshold) : nlohmann::json(nullptr);
  return j;
}

void run_videos(const VideosOptions& o) {
  if (o.format != "gif" && o.format != "mp4")
    throw InvalidArgument("--format: expected gif or mp4, got '" + o.format + "'");
  int w = 0, h = 0;
  render::parse_size(o.size, "--size", w, h);
  const std::filesystem::path logs = std::filesystem::path(o.dir) / "logs";
  if (!std::filesystem::is_directory(logs))
    throw IoError(o.dir + ": not an experiment folder (no logs/ folder; see docs/experiment.md)");
  io::make_directories(o.dir + "/videos");
  std::vector<std::string> damages;
  for (const auto& e : std::filesystem::directory_iterator(logs))
    if (e.is_directory()) damages.push_back(e.path().filename().string());
  std::sort(damages.begin(), damages.end());
  nlohmann::json index = nlohmann::json::array();
  std::string md = "# Gaits of " + o.dir +
                   "\n\nPer damage: sIT&E's best safe trial and IT&E's best (fastest) trial, "
                   "replayed without noise (generated by `safe-ite videos`).\n";
  for (const std::string& damage : damages) {
    md += "\n## " + damage + "\n\n";
    for (const auto& [algo, safe_only, role] :
         {std::tuple<const char*, bool, const char*>{"site", true, "best safe"}, {"ite", false, "best"}}) {
      const std::optional<Pick> pick = fastest(logs / damage / algo, safe_only);
      const std::string name = std::string(algo == std::string("site") ? "sIT&E" : "IT&E") + " " + role;
      if (!pick) {
        md += "*" + name + ": no such trial in the logs.*\n\n";
        continue;
      }
      nlohmann::json j = render_pick(o, *pick, damage + "_" + algo, w, h);
      j["damage"] = damage;
      j["algorithm"] = algo;
      j["role"] = role;
      char line[256];
      std::snprintf(line, sizeof line,
                    "**%s**: %s (logged %.3f m/s, %s; replayed %.3f m/s, safety %.2f BW)\n\n", name.c_str(),
                    j["label"].get<std::string>().c_str(), pick->speed, pick->safe ? "safe" : "unsafe",
                    j["speed"].is_number() ? j["speed"].get<double>() : 0.0,
                    j["safety"].is_number() ? j["safety"].get<double>() : 0.0);
      md += line;
      md += "![" + name + "](" + j["video"].get<std::string>() + ") ![force](" +
            j["plot"].get<std::string>() + ")\n\n";
      index.push_back(j);
      std::printf("%-30s %-16s %s\n", damage.c_str(), name.c_str(),
                  (o.dir + "/videos/" + j["video"].get<std::string>()).c_str());
    }
  }
  io::atomic_write_file(o.dir + "/videos/index.json", index.dump(1));
  io::atomic_write_file(o.dir + "/videos/index.md", md);
  std::printf("wrote %s/videos/index.md\n", o.dir.c_str());
}

void setup_videos(CLI::App& app) {
  auto o = std::make_shared<VideosOptions>();
  CLI::App* cmd = app.add_subcommand(
      "videos",
      "Per damage of an experiment folder: clips of sIT&E's best safe gait and IT&E's best gait with their\n"
      "force plots, in DIR/videos/ (index.md; scripts/results_md.py links them). Renders headless.");
  cmd->add_option("dir", o->dir, "Experiment output folder (holds logs/)")->required();
  cmd->add_option("--format", o->format, "gif or mp4")->capture_default_str();
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT of each clip")->capture_default_str();
  cmd->add_option("--fps", o->fps, "Frames per second")->check(app::kPositive)->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Clip length in s (default: the runs' episode)")
      ->check(app::kPositive);
  cmd->callback([o] { run_videos(*o); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 57, setup_videos);
