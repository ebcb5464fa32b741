# The dependency diagram of docs/architecture.md, generated from the build: each of the project's
# targets (the libraries, the safe-ite CLI, the Python module) with what it links (its
# LINK_LIBRARIES), the notable external libraries under readable names, and the run-time
# dependencies a target declares in its SAFEITE_RUNTIME_DEPENDS property (a library it opens with
# dlopen, a program it starts). Written at every configure, deterministic (sorted), into the build:
#   dependencies.dot   the graph (docs/dependencies.dot is the committed copy, drawn as
#                      docs/dependencies.svg by graphviz's dot)
#   dependencies.md    the same as a table (embedded in docs/architecture.md)
# The test dependency_graph (tests/scripts, label unit) fails when the committed copies are stale;
# `cmake --build build --target dependency_graph` rewrites them (cmake/dependency_graph.cmake).
# Only the full configuration (sim, MPI, Python module) is the committed one.

# External names: "regex|id|label", first match wins; an id "-" is ignored (system and compiler
# libraries, our own warning flags). Absolute paths that match nothing are a found package's own
# dependencies (HDF5 lists libz, libcurl, ...) and are ignored too.
set(SAFEITE_GRAPH_EXTERNALS
  "^safeite_options$|-|"
  "^Threads::Threads$|-|"
  "^dl$|-|"
  "^Python::|-|"  # the Python C API, which pybind11 stands for
  "^Eigen3::|Eigen|Eigen"
  "^yaml-cpp|yaml_cpp|yaml-cpp"
  "^nlohmann_json::|nlohmann_json|nlohmann-json"
  "^spdlog::|spdlog|spdlog"
  "hdf5|HDF5|HDF5"
  "nanoflann|nanoflann|nanoflann"
  "^mujoco::|MuJoCo|MuJoCo"
  "^MPI::|OpenMPI|OpenMPI"
  "^PNG::|libpng|libpng"
  "^glfw|GLFW|GLFW"
  "HTTPLIB|cpp_httplib|cpp-httplib"
  "^CLI11::|CLI11|CLI11"
  "pybind11|pybind11|pybind11"
  # run-time only (SAFEITE_RUNTIME_DEPENDS)
  "^EGL$|EGL|libEGL (dlopen)"
  "^CycloneDDS$|CycloneDDS|CycloneDDS libddsc (dlopen)"
  "^ffmpeg$|ffmpeg|ffmpeg (child process)"
  "^scripts$|scripts|scripts/*.py (python3)")

# The short name of one of our targets: safeite_core -> core, safe-ite -> safe_ite, ...
function(_safeite_graph_id target out)
  if(target STREQUAL "safe-ite")
    set(${out} safe_ite PARENT_SCOPE)
  elseif(target STREQUAL "safeite_python")
    set(${out} python PARENT_SCOPE)
  else()
    string(REGEX REPLACE "^safeite_" "" _id "${target}")
    set(${out} ${_id} PARENT_SCOPE)
  endif()
endfunction()

# The external "id|label" of a link item, "-" to ignore it, "" if unknown.
function(_safeite_graph_external item out)
  set(${out} "" PARENT_SCOPE)
  foreach(entry IN LISTS SAFEITE_GRAPH_EXTERNALS)
    string(REPLACE "|" ";" _parts "${entry}")
    list(GET _parts 0 _regex)
    list(GET _parts 1 _id)
    list(LENGTH _parts _n)
    set(_label "")
    if(_n GREATER 2)
      list(GET _parts 2 _label)
    endif()
    if(item MATCHES "${_regex}")
      if(_id STREQUAL "-")
        set(${out} "-" PARENT_SCOPE)
      else()
        set(${out} "${_id}|${_label}" PARENT_SCOPE)
      endif()
      return()
    endif()
  endforeach()
  if(IS_ABSOLUTE "${item}")
    set(${out} "-" PARENT_SCOPE)
  endif()
endfunction()

# The targets one of ours links, as ids: sets <out>_own (our targets) and <out>_ext ("id|label").
function(_safeite_graph_links target own_targets out)
  set(_own "")
  set(_ext "")
  get_target_property(_libs ${target} LINK_LIBRARIES)
  if(NOT _libs)
    set(_libs "")
  endif()
  foreach(item IN LISTS _libs)
    while(item MATCHES "^\\$<[A-Za-z_]+:(.*)>$")  # $<BUILD_INTERFACE:x>, $<LINK_ONLY:x>
      set(item "${CMAKE_MATCH_1}")
    endwhile()
    if(TARGET "${item}")
      get_target_property(_real "${item}" ALIASED_TARGET)
      if(_real)
        set(item ${_real})
      endif()
    endif()
    if(item IN_LIST own_targets)
      _safeite_graph_id(${item} _id)
      list(APPEND _own ${_id})
      continue()
    endif()
    _safeite_graph_external("${item}" _e)
    if(_e STREQUAL "")
      message(WARNING "dependency graph: no name for '${item}' (linked by ${target}); add it to "
                      "SAFEITE_GRAPH_EXTERNALS in cmake/SafeIteDependencyGraph.cmake")
      string(MAKE_C_IDENTIFIER "${item}" _id)
      set(_e "${_id}|${item}")
    endif()
    if(NOT _e STREQUAL "-")
      list(APPEND _ext "${_e}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _own)
  list(REMOVE_DUPLICATES _ext)
  list(SORT _own)
  list(SORT _ext)
  set(${out}_own "${_own}" PARENT_SCOPE)
  set(${out}_ext "${_ext}" PARENT_SCOPE)
endfunction()

# The run-time dependencies a target declares, as sorted "id|label".
function(_safeite_graph_runtime target out)
  get_target_property(_run ${target} SAFEITE_RUNTIME_DEPENDS)
  set(_ext "")
  if(_run)
    foreach(r IN LISTS _run)
      _safeite_graph_external("${r}" _e)
      if(_e STREQUAL "" OR _e STREQUAL "-")
        message(FATAL_ERROR "${target}: SAFEITE_RUNTIME_DEPENDS '${r}' is not in SAFEITE_GRAPH_EXTERNALS")
      endif()
      list(APPEND _ext "${_e}")
    endforeach()
    list(SORT _ext)
  endif()
  set(${out} "${_ext}" PARENT_SCOPE)
endfunction()

# How high a target stands: 0 for one that uses none of ours, else 1 + the highest it uses. Reads
# _deps_<id> for each id in `ids`; sets _level_<id> in the caller.
macro(_safeite_graph_levels ids)
  foreach(_i IN LISTS ${ids})
    set(_level_${_i} 0)
  endforeach()
  foreach(_pass IN LISTS ${ids})  # a longest path has fewer edges than there are targets
    foreach(_i IN LISTS ${ids})
      foreach(_d IN LISTS _deps_${_i})
        math(EXPR _above "${_level_${_d}} + 1")
        if(_above GREATER _level_${_i})
          set(_level_${_i} ${_above})
        endif()
      endforeach()
    endforeach()
  endforeach()
endmacro()

# What each target uses directly or through others (_reach_<id>), and which of its direct uses a
# longer path implies as well (_implied_<id>: not drawn, so that the layers stand out; the table
# lists them). Needs _deps_<id> and _level_<id>.
macro(_safeite_graph_reach ids)
  set(_by_level "")
  foreach(_i IN LISTS ${ids})
    math(EXPR _k "100 + ${_level_${_i}}")
    list(APPEND _by_level "${_k}@${_i}")
  endforeach()
  list(SORT _by_level)
  list(TRANSFORM _by_level REPLACE "^[0-9]+@" "")
  foreach(_i IN LISTS _by_level)  # lowest first: the reach of what it uses is known
    set(_reach_${_i} "${_deps_${_i}}")
    foreach(_d IN LISTS _deps_${_i})
      list(APPEND _reach_${_i} ${_reach_${_d}})
    endforeach()
    list(REMOVE_DUPLICATES _reach_${_i})
    set(_implied_${_i} "")
    foreach(_d IN LISTS _deps_${_i})
      foreach(_w IN LISTS _deps_${_i})
        if(NOT _w STREQUAL _d AND _d IN_LIST _reach_${_w})
          list(APPEND _implied_${_i} ${_d})
          break()
        endif()
      endforeach()
    endforeach()
  endforeach()
endmacro()

# "a|b" -> the lists' items a and b in <out>_id, <out>_label.
macro(_safeite_graph_split entry out)
  string(REPLACE "|" ";" _parts "${entry}")
  list(GET _parts 0 ${out}_id)
  list(GET _parts 1 ${out}_label)
endmacro()

# Writes <dot_file> and <md_file> for our targets (their CMake names). The table lists the targets
# from the top of the graph (safe-ite, the Python module) down to core.
function(safeite_write_dependency_graph dot_file md_file)
  set(_targets ${ARGN})
  set(_ids "")
  foreach(t IN LISTS _targets)
    _safeite_graph_id(${t} _id)
    list(APPEND _ids ${_id})
    _safeite_graph_links(${t} "${_targets}" _l)
    set(_deps_${_id} "${_l_own}")
    set(_ext_${_id} "${_l_ext}")
    _safeite_graph_runtime(${t} _run_${_id})
    set(_label_${_id} ${_id})
  endforeach()
  set(_label_safe_ite "safe-ite (apps)")
  set(_label_python "safeite (python)")
  _safeite_graph_levels(_ids)
  _safeite_graph_reach(_ids)

  set(_nodes "")
  set(_edges "")
  set(_externals "")
  set(_rows "")
  set(_implied "")
  foreach(_id IN LISTS _ids)
    list(APPEND _nodes
         "  ${_id} [label=\"${_label_${_id}}\", shape=box, style=\"rounded,filled\", fillcolor=\"#dbe8f7\"]")
    set(_uses "")
    foreach(d IN LISTS _deps_${_id})
      if(d IN_LIST _implied_${_id})
        list(APPEND _implied "  // ${_id} -> ${d}")
      else()
        list(APPEND _edges "  ${_id} -> ${d}")
      endif()
      list(APPEND _uses "`${d}`")
    endforeach()
    set(_libs "")
    foreach(e IN LISTS _ext_${_id})
      _safeite_graph_split("${e}" _x)
      list(APPEND _externals
           "  ${_x_id} [label=\"${_x_label}\", shape=ellipse, style=filled, fillcolor=\"#eeeeee\"]")
      list(APPEND _edges "  ${_id} -> ${_x_id} [color=\"#999999\"]")
      list(APPEND _libs "${_x_label}")
    endforeach()
    set(_runs "")
    foreach(e IN LISTS _run_${_id})
      _safeite_graph_split("${e}" _x)
      list(APPEND _externals
           "  ${_x_id} [label=\"${_x_label}\", shape=note, style=filled, fillcolor=\"#fff3d6\"]")
      list(APPEND _edges "  ${_id} -> ${_x_id} [style=dashed, color=\"#b07d00\"]")
      list(APPEND _runs "${_x_label}")
    endforeach()
    foreach(_v _uses _libs _runs)
      list(JOIN ${_v} ", " ${_v})
    endforeach()
    math(EXPR _key "150 - ${_level_${_id}}")  # three digits: sorts the highest first
    list(APPEND _rows "${_key}${_id}@| `${_label_${_id}}` | ${_uses} | ${_libs} | ${_runs} |")
  endforeach()
  foreach(_v _nodes _edges _implied _externals _rows)
    list(REMOVE_DUPLICATES ${_v})
    list(SORT ${_v})
  endforeach()
  list(TRANSFORM _rows REPLACE "^[^@]*@" "")
  list(JOIN _nodes "\n" _nodes)
  list(JOIN _externals "\n" _externals)
  list(JOIN _edges "\n" _edges)
  list(JOIN _implied "\n" _implied)
  list(JOIN _rows "\n" _rows)
  file(WRITE ${dot_file}.tmp
    "// safe-ite's targets and what each uses, generated from the build by\n"
    "// cmake/SafeIteDependencyGraph.cmake: do not edit. Solid: linked; dashed: needed at run time,\n"
    "// not linked. A link that a longer path implies is not drawn (listed at the end).\n"
    "// Regenerate: cmake --build build --target dependency_graph\n"
    "digraph safeite {\n"
    "  graph [rankdir=TB, fontname=\"Helvetica\", nodesep=0.25, ranksep=0.45]\n"
    "  node [fontname=\"Helvetica\", fontsize=11, height=0.3]\n"
    "  edge [arrowsize=0.6]\n"
    "${_nodes}\n${_externals}\n${_edges}\n"
    "  // also linked, and implied by a longer path:\n${_implied}\n}\n")
  file(WRITE ${md_file}.tmp
    "| target | uses (ours) | links (external) | at run time |\n|---|---|---|---|\n${_rows}\n")
  # rewritten only when changed, so that nothing that reads them is rebuilt for nothing
  configure_file(${dot_file}.tmp ${dot_file} COPYONLY)
  configure_file(${md_file}.tmp ${md_file} COPYONLY)
endfunction()

get_property(_graph_targets GLOBAL PROPERTY SAFEITE_EXPORTED_TARGETS)
foreach(_t safe-ite safeite_python)
  if(TARGET ${_t})
    list(APPEND _graph_targets ${_t})
  endif()
endforeach()
safeite_write_dependency_graph(${PROJECT_BINARY_DIR}/dependencies.dot ${PROJECT_BINARY_DIR}/dependencies.md
                               ${_graph_targets})

find_program(SAFEITE_DOT dot)
add_custom_target(dependency_graph
  COMMAND ${CMAKE_COMMAND} -DMODE=update -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DDOT=${SAFEITE_DOT} -P ${PROJECT_SOURCE_DIR}/cmake/dependency_graph.cmake
  COMMENT "Rewriting docs/dependencies.dot, docs/dependencies.svg and the table in docs/architecture.md"
  VERBATIM)
