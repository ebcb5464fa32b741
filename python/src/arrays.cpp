// Argument checks and conversions shared by the binding files (bindings.hpp).

#include <cmath>

#include "bindings.hpp"
#include "safeite/core/error.hpp"

namespace safeite::python {

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

DoubleArray as_array(py::handle obj, const std::string& name) {
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
      py::isinstance<py::dict>(obj)) {
    throw py::type_error(name + ": expected an array of numbers, got " +
                         std::string(py::str(obj.get_type().attr("__name__"))));
  }
  DoubleArray a = DoubleArray::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(name + ": expected an array of numbers, got " +
                         std::string(py::str(obj.get_type().attr("__name__"))));
  }
  return a;
}

void check_finite(const double* data, std::size_t n, const std::string& name, bool finite = true) {
  for (std::size_t i = 0; i < n; ++i) {
    if (finite ? !std::isfinite(data[i]) : std::isnan(data[i])) {
      throw InvalidArgument(name + ": value " + std::to_string(i) + " is not finite (" +
                            std::to_string(data[i]) + ")");
    }
  }
}

}  // namespace

std::vector<double> vector_arg(py::handle obj, const std::string& name, std::ptrdiff_t size, bool finite) {
  const DoubleArray a = as_array(obj, name);
  if (a.ndim() != 1)
    throw InvalidArgument(name + ": expected a 1-D array, got " + std::to_string(a.ndim()) + "-D");
  if (size >= 0 && a.shape(0) != size) {
    throw InvalidArgument(name + ": expected " + std::to_string(size) + " values, got " +
                          std::to_string(a.shape(0)));
  }
  check_finite(a.data(), static_cast<std::size_t>(a.size()), name, finite);
  return std::vector<double>(a.data(), a.data() + a.size());
}

Eigen::VectorXd eigen_vector_arg(py::handle obj, const std::string& name, std::ptrdiff_t size) {
  const std::vector<double> v = vector_arg(obj, name, size);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

RowMatrix matrix_arg(py::handle obj, const std::string& name, std::ptrdiff_t cols) {
  const DoubleArray a = as_array(obj, name);
  if (a.ndim() != 2)
    throw InvalidArgument(name + ": expected a 2-D array, got " + std::to_string(a.ndim()) + "-D");
  if (cols >= 0 && a.shape(1) != cols) {
    throw InvalidArgument(name + ": expected " + std::to_string(cols) + " columns, got " +
                          std::to_string(a.shape(1)));
  }
  check_finite(a.data(), static_cast<std::size_t>(a.size()), name);
  return Eigen::Map<const RowMatrix>(a.data(), a.shape(0), a.shape(1));
}

double number_arg(py::handle obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) ||
      !(py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj) || py::hasattr(obj, "__float__"))) {
    throw py::type_error(name + ": expected a number, got " +
                         std::string(py::str(obj.get_type().attr("__name__"))));
  }
  const double v = obj.cast<double>();
  if (!std::isfinite(v)) throw InvalidArgument(name + ": expected a finite number, got " + std::to_string(v));
  return v;
}

py::array readonly_view(const double* data, std::ptrdiff_t rows, std::ptrdiff_t cols, py::handle owner) {
  py::array a = cols < 0 ? py::array(py::dtype::of<double>(), {rows}, {sizeof(double)}, data, owner)
                         : py::array(py::dtype::of<double>(), {rows, cols},
                                     {static_cast<py::ssize_t>(cols * sizeof(double)),
                                      static_cast<py::ssize_t>(sizeof(double))},
                                     data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

nlohmann::json to_json(py::handle obj, const std::string& where) {
  if (obj.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::isinstance<py::int_>(obj)) return obj.cast<long long>();
  if (py::isinstance<py::float_>(obj)) {
    const double v = obj.cast<double>();
    if (!std::isfinite(v))
      throw InvalidArgument(where + ": expected a finite number, got " + std::to_string(v));
    return v;
  }
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::dict>(obj)) {
    nlohmann::json j = nlohmann::json::object();
    for (auto item : obj.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first)) throw py::type_error(where + ": keys must be strings");
      const std::string key = item.first.cast<std::string>();
      j[key] = to_json(item.second, where + "." + key);
    }
    return j;
  }
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj) || py::isinstance<py::array>(obj)) {
    nlohmann::json j = nlohmann::json::array();
    std::size_t i = 0;
    for (auto item : obj) j.push_back(to_json(item, where + "[" + std::to_string(i++) + "]"));
    return j;
  }
  if (py::hasattr(obj, "item")) return to_json(obj.attr("item")(), where);  // numpy scalars
  throw py::type_error(where + ": unsupported type " + std::string(py::str(obj.get_type().attr("__name__"))));
}

py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(from_json(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = from_json(v);
      return std::move(d);
    }
    default:
      return py::none();
  }
}

}  // namespace safeite::python
