# The `safeite` Python module (pybind11): maps, the simulated robot, ask/tell adaptation, GPs and
# acquisitions, map building (docs/python.md). Built for Debian's /usr/bin/python3, the interpreter
# with Debian's numpy, never for whatever python3 comes first on PATH (a pyenv one has no numpy).
#   SAFEITE_WITH_PYTHON: AUTO (default: build when pybind11-dev and python3-dev are found), ON, OFF.
#   SAFEITE_PYTHON_EXECUTABLE: the interpreter to build for (default /usr/bin/python3).
# The build tree's package is build/python/safeite: PYTHONPATH=build/python /usr/bin/python3.
set(SAFEITE_WITH_PYTHON AUTO CACHE STRING "Build the safeite Python module: AUTO, ON or OFF")
set_property(CACHE SAFEITE_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(SAFEITE_WITH_PYTHON STREQUAL "OFF")
  return()
endif()
# A sanitized extension cannot load into an uninstrumented interpreter (scripts/sanitize, scripts/fuzz).
if(SAFEITE_SANITIZE AND SAFEITE_WITH_PYTHON STREQUAL "AUTO")
  message(STATUS "safe-ite: no Python module in a sanitizer build (SAFEITE_SANITIZE=${SAFEITE_SANITIZE})")
  return()
endif()
set(_py_default /usr/bin/python3)
if(NOT EXISTS ${_py_default})
  set(_py_default ${SAFEITE_PYTHON})
endif()
set(SAFEITE_PYTHON_EXECUTABLE ${_py_default} CACHE FILEPATH "Interpreter the safeite module is built for")

set(Python_EXECUTABLE ${SAFEITE_PYTHON_EXECUTABLE})
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  set(_why "pybind11 and the Python headers for ${SAFEITE_PYTHON_EXECUTABLE} were not found (apt-get install pybind11-dev python3-dev)")
  if(SAFEITE_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "SAFEITE_WITH_PYTHON=ON: ${_why}")
  endif()
  message(STATUS "safe-ite: no Python module: ${_why}")
  return()
endif()
message(STATUS "safe-ite: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# src/from_apps.cpp is the one binding file that calls safeite::pipeline (map building, a map's
# loading for adaptation, the simulated trial robot), as the CLI's commands do.
# NO_EXTRAS: no LTO (a link of minutes on 2 cores for nothing measurable) and no strip (cpack strips).
pybind11_add_module(safeite_python MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/arrays.cpp src/map.cpp src/sim.cpp src/adapter.cpp src/gp.cpp
  src/build.cpp src/from_apps.cpp)
target_include_directories(safeite_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(safeite_python PRIVATE safeite::core safeite::gp safeite::bo safeite::qd safeite::sim
                                             safeite::ite safeite::pipeline safeite::options)
set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/safeite)
set_target_properties(safeite_python PROPERTIES OUTPUT_NAME _safeite LIBRARY_OUTPUT_DIRECTORY ${_pkg})

# The pure-Python part of the package, copied next to the extension on every build.
set(_py_files __init__.py __init__.pyi gp.pyi py.typed)
set(_copied)
foreach(f IN LISTS _py_files)
  add_custom_command(OUTPUT ${_pkg}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/safeite/${f} ${_pkg}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/safeite/${f} VERBATIM)
  list(APPEND _copied ${_pkg}/${f})
endforeach()
add_custom_target(safeite_python_files ALL DEPENDS ${_copied})
add_dependencies(safeite_python safeite_python_files)

# Installed where Debian's interpreter looks: <prefix>/lib/python3/dist-packages for /usr (Debian's
# own packages), <prefix>/lib/python3.X/dist-packages elsewhere (/usr/local is on Debian's sys.path).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_site lib/python3/dist-packages)
else()
  set(_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(SAFEITE_PYTHON_INSTALL_DIR ${_site} CACHE STRING "Where the safeite package is installed, relative to the prefix")
install(TARGETS safeite_python LIBRARY DESTINATION ${SAFEITE_PYTHON_INSTALL_DIR}/safeite COMPONENT runtime)
foreach(f IN LISTS _py_files)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/safeite/${f} DESTINATION ${SAFEITE_PYTHON_INSTALL_DIR}/safeite
          COMPONENT runtime)
endforeach()
# The .deb: the module is built for this interpreter's minor version (dpkg-shlibdeps cannot see it:
# extension modules do not link libpython). Read by cmake/SafeItePackage.cmake.
math(EXPR _next_minor "${Python_VERSION_MINOR} + 1")
set(SAFEITE_PYTHON_DEB_DEPENDS
    "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${_next_minor})"
    PARENT_SCOPE)

if(SAFEITE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
