#pragma once
// What a library step that is a script (the experiment's report, a map's heatmap, a gait's force
// plot) is handed to run it. The libraries never start an interpreter themselves: the command line
// gives them its one runner (apps/python_scripts.hpp: $SAFEITE_PYTHON, else /usr/bin/python3, on
// the scripts of data::scripts_dir()), and a test can give them a fake.

#include <string>
#include <vector>

namespace safeite {

// One run of a script.
struct ScriptCall {
  std::string script;                 // a file of the scripts folder, e.g. "map_heatmap.py"
  std::vector<std::string> args;      // its arguments, passed as they are (no shell)
  std::vector<std::string> modules;   // Python modules checked before the run (none: not checked)
  std::vector<std::string> packages;  // the Debian packages it needs, named when it fails
};

class ScriptRunner {
 public:
  virtual ~ScriptRunner() = default;
  // The script's path; IoError naming it, and how to point at its folder, when it is missing.
  virtual std::string find(const std::string& script) const = 0;
  // Runs the call with stdout and stderr passed through. IoError naming the script and how it
  // ended ("exited with status 1") when it fails; naming the interpreter when it or a module of
  // `call.modules` is missing.
  virtual void run(const ScriptCall& call) const = 0;
};

}  // namespace safeite
