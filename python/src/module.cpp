// The safeite Python module (docs/python.md): one bind_* function per bound area.

#include "bindings.hpp"
#include "safeite/core/version.hpp"

PYBIND11_MODULE(_safeite, m) {
  namespace sp = safeite::python;
  m.doc() = "safe-ite: safety-aware robot damage recovery (maps, simulated robot, ask/tell adaptation, GPs)";
  m.attr("__version__") = safeite::kVersion;
  m.attr("build_commit") = safeite::kGitCommit;
  sp::bind_errors(m);
  sp::bind_map(m);
  sp::bind_sim(m);
  sp::bind_adapter(m);
  sp::bind_simulated_robot(m);
  sp::bind_build(m);
  pybind11::module_ gp =
      m.def_submodule("gp", "Gaussian processes over a candidate set and the acquisitions of safeite::bo");
  sp::bind_gp(gp);
}
