// safe-ite's error types as Python exceptions: safeite.Error is the base of every one, and each
// also derives from the built-in exception a Python caller expects (ValueError for bad arguments
// and configs, OSError for files, RuntimeError for robots and call order). Messages are the C++
// ones, i.e. the CLI's.

#include "bindings.hpp"
#include "safeite/core/error.hpp"

namespace safeite::python {

namespace {

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, PyObject* builtin,
                        const char* doc) {
  const std::string qualified = std::string("safeite.") + name;
  py::tuple bases =
      builtin ? py::make_tuple(py::handle(base), py::handle(builtin)) : py::make_tuple(py::handle(base));
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));  // the module holds a reference; the class lives as long
  return cls;
}

}  // namespace

void bind_errors(py::module_& m) {
  static PyObject* error =
      new_exception(m, "Error", PyExc_Exception, nullptr, "Base of every error safe-ite raises.");
  static PyObject* invalid =
      new_exception(m, "InvalidArgument", error, PyExc_ValueError,
                    "A value outside what the API accepts (wrong size, NaN, out of range).");
  static PyObject* config =
      new_exception(m, "ConfigError", error, PyExc_ValueError, "A configuration file or value is malformed.");
  static PyObject* io = new_exception(m, "IoError", error, PyExc_OSError,
                                      "A file could not be read or written, or it is corrupt or foreign.");
  static PyObject* numeric = new_exception(m, "NumericError", error, PyExc_ArithmeticError,
                                           "The physics or a numeric routine failed.");
  static PyObject* robot =
      new_exception(m, "RobotError", error, PyExc_RuntimeError, "Talking to a robot failed.");
  static PyObject* state =
      new_exception(m, "StateError", error, PyExc_RuntimeError,
                    "An API was used out of order (tell() without ask(), resume of a finished run).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const ConfigError& e) {
      PyErr_SetString(config, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(io, e.what());
    } catch (const NumericError& e) {
      PyErr_SetString(numeric, e.what());
    } catch (const RobotError& e) {
      PyErr_SetString(robot, e.what());
    } catch (const StateError& e) {
      PyErr_SetString(state, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

}  // namespace safeite::python
