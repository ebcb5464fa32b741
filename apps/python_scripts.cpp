#include "python_scripts.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "safeite/core/child_process.hpp"
#include "safeite/core/data_dir.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::app {

namespace {

std::string join(const std::vector<std::string>& words, const std::string& sep, const std::string& last) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i)
    s += (i == 0 ? "" : i + 1 == words.size() ? last : sep) + words[i];
  return s;
}

std::string python_from_environment() {
  const char* env = std::getenv("SAFEITE_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

}  // namespace

PythonScripts::PythonScripts() : python_(python_from_environment()) {}

PythonScripts::PythonScripts(std::string python, std::string scripts_dir)
    : python_(std::move(python)), scripts_dir_(std::move(scripts_dir)) {}

std::string PythonScripts::find(const std::string& script) const {
  const std::string path = (scripts_dir_.empty() ? data::scripts_dir() : scripts_dir_) + "/" + script;
  if (!io::file_exists(path))
    throw IoError(path + ": script not found (set SAFEITE_SCRIPTS_DIR to the folder holding it)");
  return path;
}

void PythonScripts::check_interpreter(const ScriptCall& call) const {
  const std::vector<std::string>& needs = call.modules.empty() ? call.packages : call.modules;
  const std::string with = needs.empty() ? "" : " to one with " + join(needs, ", ", " and ");
  const std::string missing =
      python_ + ": no such interpreter (install python3, or set SAFEITE_PYTHON" + with + ")";
  if (python_.find('/') != std::string::npos && !io::file_exists(python_)) throw IoError(missing);
  if (call.modules.empty()) return;
  const ProcessOutput probe = run_process({python_, "-c", "import " + join(call.modules, ", ", ", ")});
  if (probe.status.kind() == ExitStatus::Kind::kNotFound) throw IoError(missing);
  if (!probe.status.success()) {
    throw IoError(python_ + " lacks " + join(call.modules, ", ", " or ") + " (Debian: apt-get install " +
                  join(call.packages, " ", " ") + "; or set SAFEITE_PYTHON)");
  }
}

void PythonScripts::run(const ScriptCall& call) const {
  const std::string path = find(call.script);
  check_interpreter(call);
  std::vector<std::string> argv = {python_, path};
  argv.insert(argv.end(), call.args.begin(), call.args.end());
  // The script writes to the same stdout: ours goes first.
  std::cout.flush();
  std::fflush(stdout);
  ChildOptions streams;
  streams.own_process_group = false;
  const ExitStatus status = ChildProcess::spawn(argv, streams).wait();
  if (status.success()) return;
  if (!status.started()) throw IoError(python_ + ": cannot run the Python interpreter: it " + status.text());
  throw IoError(path + " failed: " + python_ + " " + status.text() + " (its message is above)" +
                (call.packages.empty() ? "" : "; it needs " + join(call.packages, ", ", " and ")));
}

const PythonScripts& python_scripts() {
  static const PythonScripts runner;
  return runner;
}

}  // namespace safeite::app
