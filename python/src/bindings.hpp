#pragma once
// Shared by the binding files of the safeite Python module: one bind_* function per bound area,
// and the argument checks that turn wrong shapes, NaN and wrong types into Python exceptions
// (safeite.InvalidArgument, a ValueError, or TypeError) naming the argument.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace safeite::python {

namespace py = pybind11;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void bind_errors(py::module_& m);
void bind_map(py::module_& m);
void bind_sim(py::module_& m);
void bind_adapter(py::module_& m);
void bind_gp(py::module_& gp);
void bind_build(py::module_& m);
void bind_simulated_robot(py::module_& m);

// A 1-D array of finite numbers (any sequence numpy converts); `size` >= 0 requires that length.
// finite = false admits +-inf (log scores), never NaN.
std::vector<double> vector_arg(py::handle obj, const std::string& name, std::ptrdiff_t size = -1,
                               bool finite = true);
Eigen::VectorXd eigen_vector_arg(py::handle obj, const std::string& name, std::ptrdiff_t size = -1);
// A 2-D array of finite numbers; `cols` >= 0 requires that many columns.
RowMatrix matrix_arg(py::handle obj, const std::string& name, std::ptrdiff_t cols = -1);
// A finite float (TypeError for a non-number, InvalidArgument for NaN/inf).
double number_arg(py::handle obj, const std::string& name);

// A read-only numpy view of `rows` x `cols` doubles (cols < 0: 1-D) that keeps `owner` alive.
py::array readonly_view(const double* data, std::ptrdiff_t rows, std::ptrdiff_t cols, py::handle owner);
// A fresh numpy array (copy).
py::array_t<double> to_numpy(const Eigen::VectorXd& v);
py::array_t<double> to_numpy(const std::vector<double>& v);

// Python objects (dict, list, str, int, float, bool, None, numpy scalars/arrays) to JSON and back;
// TypeError naming `where` and the key for anything else, InvalidArgument for NaN.
nlohmann::json to_json(py::handle obj, const std::string& where);
py::object from_json(const nlohmann::json& j);

}  // namespace safeite::python
