#pragma once
// The short clip with its force plot that `videos`, `adapt --video` and `report --videos` write: one
// flag set (--video-size, --video-fps) over render::ClipOptions, and the join of a resolved gait
// (pipeline) with the renderer (render), which the two libraries leave to the CLI.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "safeite/pipeline/gait_source.hpp"
#include "safeite/render/clip_options.hpp"

namespace safeite::app {

using render::check_clip_output;  // before any long work (render/clip_options.hpp)
using render::clip_plot_path;
using ClipOptions = render::ClipOptions;

// --<prefix>size, --<prefix>fps, --<prefix>seconds ("" for `videos`, "video-" for adapt and report).
void add_clip_options(CLI::App& cmd, ClipOptions& options, const std::string& prefix);

// Draws `gait` (noise-free replay) to `video` (.gif, .mp4 or .png) and its force plot to `plot`;
// returns the replayed {"speed", "safety"}.
nlohmann::json write_clip(const pipeline::Gait& gait, const ClipOptions& options, const std::string& video,
                          const std::string& plot);

// Every experiment's videos (sIT&E's best safe and IT&E's best gait per damage) into DIR/videos/.
void write_experiment_clips(const std::string& dir, const std::string& format, const ClipOptions& options);

// `adapt --video`: the log's best safe trial (pipeline::best_safe_gait) as a clip and its force plot;
// a run without a safe trial has none to show (a warning, not an error: the run itself succeeded).
// `json`: report on stderr, so that stdout stays one JSON object.
void write_best_safe_clip(const std::string& log, const std::string& video, const ClipOptions& options,
                          bool json);

}  // namespace safeite::app
