#pragma once
// Where safe-ite finds its own files (models/, configs/, experiments/, scripts/), and built-in
// names such as `--robot icub_crawler` or `--config quick`.
//
// The data folder is, in this order:
//   1. $SAFEITE_DATA_DIR, when set;
//   2. the source tree, for a program or module that runs from the build tree;
//   3. installed: for the executable (/proc/self/exe, however it was started: by name from PATH,
//      by a relative or absolute path, through a symlink) <its folder>/../share/safe-ite; for the
//      Python module (the shared object dladdr names) <prefix>/share/safe-ite of the nearest
//      folder above it that has one. So an installed prefix can be moved;
//   4. the install prefix's share/safe-ite, as configured;
//   5. the source tree, when it still exists.
// Nothing is taken from the current directory.

#include <string>
#include <vector>

namespace safeite::data {

// The data folder; throws IoError naming every place looked in when none holds safe-ite's files.
std::string data_dir();

// The Python scripts (report, heatmap): $SAFEITE_SCRIPTS_DIR when set, else <data dir>/scripts.
std::string scripts_dir();

// The built-in files of a kind: "configs" (robots and map configs) or "experiments" (presets).
// Sorted names without the .yaml extension.
std::vector<std::string> builtin_names(const std::string& folder);

// Resolves a command-line file argument. An existing path is returned as given (an explicit path
// always wins); a bare name (no '/', no ".yaml") is looked up as <data dir>/<folder>/<name>.yaml;
// anything else is returned unchanged, so that its reader reports the missing file. An unknown
// bare name throws InvalidArgument listing the built-in names. `what` names the argument in
// messages, e.g. "--robot".
std::string resolve(const std::string& argument, const std::string& folder, const std::string& what);

}  // namespace safeite::data
