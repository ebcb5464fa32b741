#pragma once
// The flags of a gait source for `safe-ite render` (pipeline::GaitSourceOptions).

#include <CLI/CLI.hpp>

#include "safeite/pipeline/gait_source.hpp"

namespace safeite::app {

// A cell's flat index: below the most cells a map may have (qd::kMaxCells); --cell of render and view.
Range cell_range();

// --params, --reference, --map, --cell, --best, --log, --trial, --best-safe, --robot, --damage,
// --threshold.
void add_gait_source_options(CLI::App& cmd, pipeline::GaitSourceOptions& options);

}  // namespace safeite::app
