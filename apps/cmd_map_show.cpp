// `safe-ite map show MAP.h5 [--json] [--heatmap PNG]` and `safe-ite map export MAP.h5 --csv CSV`:
// inspect a behavior-performance map written by `map build` (docs/archive-format.md).

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "python_scripts.hpp"
#include "safeite/core/io.hpp"
#include "safeite/pipeline/map_description.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/map_summary.hpp"

namespace {

using namespace safeite;

struct ShowOptions {
  std::string map;
  bool json = false;
  std::string heatmap;
  std::string heatmap_dims;  // CVT maps: "X,Y", the two dimensions of the Voronoi projection
  pipeline::MapDescriptionOptions measures;
};

struct ExportOptions {
  std::string map;
  std::string csv;
};

void run_show(const ShowOptions& o) {
  if (!o.heatmap.empty()) pipeline::heatmap_script(app::python_scripts());  // fail before printing anything
  const pipeline::MapDescription d = pipeline::describe_map(o.map, qd::load_archive(o.map), o.measures);
  std::cout << (o.json ? d.json.dump() + "\n" : d.text);
  if (!o.heatmap.empty()) {
    pipeline::draw_map_heatmap(app::python_scripts(), o.map, o.heatmap, o.heatmap_dims);
    if (!o.json) std::cout << "heatmap:          " << o.heatmap << "\n";
  }
}

void run_export(const ExportOptions& o) {
  const qd::ArchiveFile file = qd::load_archive(o.map);
  io::atomic_write_file(o.csv, qd::archive_to_csv(file.archive));
  std::fprintf(stderr, "wrote %zu elites to %s\n", file.archive.size(), o.csv.c_str());
}

void setup_show(CLI::App& app) {
  auto opts = std::make_shared<ShowOptions>();
  CLI::App* cmd =
      app.add_subcommand("show", "Print a map's coverage, QD-score, best speed and safety distribution");
  cmd->add_option("map", opts->map, "Map file (HDF5) written by `safe-ite map build`")->required();
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of text");
  cmd->add_option("--heatmap", opts->heatmap,
                  "Also draw the nested 2-D heatmap of the map (colour = objective) into this PNG file");
  cmd->add_option(
      "--heatmap-dims", opts->heatmap_dims,
      "CVT maps: the two dimensions of the Voronoi heatmap, X,Y by name (default: the first two)");
  cmd->add_option("--speed-measure", opts->measures.speed_measure, "Measure that ranks elites by speed")
      ->capture_default_str();
  cmd->add_option("--safety-measure", opts->measures.safety_measure,
                  "Measure compared with the safety threshold")
      ->capture_default_str();
  cmd->callback([opts, cmd] {
    opts->measures.explicit_measures = cmd->count("--speed-measure") + cmd->count("--safety-measure") > 0;
    run_show(*opts);
  });
}

void setup_export(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd =
      app.add_subcommand("export", "Export a map's elites to CSV (one row per elite, with a header)");
  cmd->add_option("map", opts->map, "Map file (HDF5) written by `safe-ite map build`")->required();
  cmd->add_option("--csv", opts->csv, "Output CSV file")->required();
  cmd->callback([opts] { run_export(*opts); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("map", 20, setup_show);
SAFEITE_REGISTER_COMMAND("map", 30, setup_export);
