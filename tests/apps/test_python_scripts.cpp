// app::PythonScripts, the CLI's one script runner, on scripts this test writes: arguments reach the
// script as they are (no shell), a failure names the script and its exit status, and a missing
// script, interpreter or module is a clear error. Also where SAFEITE_PYTHON is read.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "python_scripts.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::app {
namespace {

namespace fs = std::filesystem;

const std::string kPython = std::string(SAFEITE_PYTHON).empty() ? "/usr/bin/python3" : SAFEITE_PYTHON;

// A scripts folder with args.py (writes its arguments, one a line, to its first argument) and
// fail.py (exits 3).
std::string scripts_folder() {
  const fs::path dir = fs::path(::testing::TempDir()) / "safeite_python_scripts";
  fs::create_directories(dir);
  std::ofstream(dir / "args.py") << "import sys\nopen(sys.argv[1], 'w').write('\\n'.join(sys.argv[2:]))\n";
  std::ofstream(dir / "fail.py") << "import sys\nsys.exit(3)\n";
  return dir.string();
}

std::string error_of(const PythonScripts& runner, const ScriptCall& call) {
  try {
    runner.run(call);
  } catch (const IoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an IoError running " << call.script;
  return "";
}

TEST(PythonScripts, ArgumentsReachTheScriptAsTheyAre) {
  const std::string dir = scripts_folder();
  const std::string out = dir + "/args.txt";
  const PythonScripts runner(kPython, dir);
  runner.run({"args.py", {out, "a b", "it's", "\"q\"", "$HOME", "; rm -rf x"}, {"json"}, {}});
  EXPECT_EQ(io::read_file(out), "a b\nit's\n\"q\"\n$HOME\n; rm -rf x");
}

TEST(PythonScripts, AFailingScriptIsNamedWithItsExitStatus) {
  const std::string dir = scripts_folder();
  const std::string what = error_of(PythonScripts(kPython, dir), {"fail.py", {}, {}, {"python3-h5py"}});
  EXPECT_NE(what.find(dir + "/fail.py failed"), std::string::npos) << what;
  EXPECT_NE(what.find("exited with status 3"), std::string::npos) << what;
  EXPECT_NE(what.find("it needs python3-h5py"), std::string::npos) << what;
}

TEST(PythonScripts, MissingScriptInterpreterOrModuleAreClearErrors) {
  const std::string dir = scripts_folder();
  std::string what = error_of(PythonScripts(kPython, dir), {"nope.py", {}, {}, {}});
  EXPECT_NE(what.find(dir + "/nope.py: script not found"), std::string::npos) << what;
  EXPECT_NE(what.find("SAFEITE_SCRIPTS_DIR"), std::string::npos) << what;

  what = error_of(PythonScripts("/nonexistent/python3", dir), {"fail.py", {}, {}, {}});
  EXPECT_NE(what.find("/nonexistent/python3: no such interpreter"), std::string::npos) << what;
  what = error_of(PythonScripts("safeite-no-such-python", dir), {"fail.py", {}, {}, {}});
  EXPECT_NE(what.find("safeite-no-such-python: cannot run the Python interpreter: it was not found"),
            std::string::npos)
      << what;

  what = error_of(PythonScripts(kPython, dir),
                  {"fail.py", {}, {"json", "safeite_no_such_module"}, {"python3-nothing"}});
  EXPECT_NE(what.find(kPython + " lacks json or safeite_no_such_module"), std::string::npos) << what;
  EXPECT_NE(what.find("apt-get install python3-nothing"), std::string::npos) << what;
}

TEST(PythonScripts, TheInterpreterIsSafeitePythonElseUsrBinPython3) {
  ::setenv("SAFEITE_PYTHON", "/opt/py/bin/python3", 1);
  EXPECT_EQ(PythonScripts().python(), "/opt/py/bin/python3");
  ::setenv("SAFEITE_PYTHON", "", 1);
  EXPECT_EQ(PythonScripts().python(), "/usr/bin/python3");
  ::unsetenv("SAFEITE_PYTHON");
  EXPECT_EQ(PythonScripts().python(), "/usr/bin/python3");
}

}  // namespace
}  // namespace safeite::app
