#pragma once
// The one place safe-ite starts Python: the scripts of the libraries' steps (report.py,
// map_heatmap.py, gait_plot.py; safeite::ScriptRunner) run with $SAFEITE_PYTHON, else
// /usr/bin/python3, from the scripts folder ($SAFEITE_SCRIPTS_DIR, else the data folder's
// scripts/), started from an argv (no shell, no quoting) in our process group, so that a Ctrl-C at
// the terminal stops them with us.

#include <string>

#include "safeite/core/script_runner.hpp"

namespace safeite::app {

class PythonScripts final : public ScriptRunner {
 public:
  // Reads $SAFEITE_PYTHON; the scripts folder is looked up when a script is needed.
  PythonScripts();
  // This interpreter (a path, or a name looked up on PATH) and this scripts folder (tests).
  PythonScripts(std::string python, std::string scripts_dir);

  const std::string& python() const { return python_; }
  std::string find(const std::string& script) const override;
  void run(const ScriptCall& call) const override;

 private:
  void check_interpreter(const ScriptCall& call) const;
  std::string python_;
  std::string scripts_dir_;  // "": data::scripts_dir()
};

// The runner of this process, made on first use.
const PythonScripts& python_scripts();

}  // namespace safeite::app
