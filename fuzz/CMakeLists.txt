# libFuzzer targets for every loader of outside data. Built only with clang and
# -DSAFEITE_BUILD_FUZZ=ON (see scripts/fuzz). Each target is fuzz_<name>.cpp and
# its seed corpus lives in fuzz/corpus/<name>/.
file(GLOB _fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(_fuzz_libs safeite::core)
foreach(lib gp bo qd qd_io sim ite)
  if(TARGET safeite::${lib})
    list(APPEND _fuzz_libs safeite::${lib})
  endif()
endforeach()
foreach(src IN LISTS _fuzz_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${_fuzz_libs})
  target_compile_definitions(${name} PRIVATE SAFEITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
