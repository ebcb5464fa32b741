find_package(HDF5 REQUIRED COMPONENTS CXX)
safeite_add_test(NAME test_qd
  SOURCES test_archive.cpp test_variation.cpp test_map_elites.cpp test_archive_file.cpp test_map_summary.cpp
          test_cvt.cpp test_cma_es.cpp test_emitters.cpp test_emitter_checkpoint.cpp
  LIBS safeite::qd LABELS unit)
# The file tests craft foreign and future-version files with the HDF5 API directly.
target_include_directories(test_qd PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(test_qd PRIVATE ${HDF5_LIBRARIES})

# The h5py snippet of docs/archive-format.md, run on a map written by the C++ code.
add_executable(qd_write_example_map write_example_map.cpp)
target_link_libraries(qd_write_example_map PRIVATE safeite::qd safeite::options)
add_test(NAME qd_h5py_snippet
  COMMAND sh -c "\"$<TARGET_FILE:qd_write_example_map>\" \"$1\" && \"${SAFEITE_PYTHON}\" \"${CMAKE_CURRENT_SOURCE_DIR}/read_map_h5py.py\" \"$1\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/example_map.h5)
set_tests_properties(qd_h5py_snippet PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "grid: .*elites: [0-9]+ .*safety_threshold: 0.5")
# The same snippet on a CVT map (format version 3: /grid/centroids).
add_test(NAME qd_h5py_snippet_cvt
  COMMAND sh -c "\"$<TARGET_FILE:qd_write_example_map>\" \"$1\" arm_cvt && \"${SAFEITE_PYTHON}\" \"${CMAKE_CURRENT_SOURCE_DIR}/read_map_h5py.py\" \"$1\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/example_map_cvt.h5)
set_tests_properties(qd_h5py_snippet_cvt PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "cvt: 200 centroids over .*elites: [0-9]+ .*safety_threshold: 0.5")

# scripts/convert_archive_v1.py on the version-1 golden file; the converted file must pass the
# golden test (same content, checksum intact, resumes bit-identically).
add_test(NAME qd_convert_v1
  COMMAND sh -c "rm -f \"$1\" && \"${SAFEITE_PYTHON}\" \"${PROJECT_SOURCE_DIR}/scripts/convert_archive_v1.py\" \"${PROJECT_SOURCE_DIR}/tests/data/qd/planar_arm_v1.h5\" \"$1\" && SAFEITE_GOLDEN_MAP=\"$1\" \"$2\" --gtest_filter=ArchiveFileGolden.FileStillLoadsAndResumes"
          sh ${CMAKE_CURRENT_BINARY_DIR}/planar_arm_v1_converted.h5 $<TARGET_FILE:test_qd>)
set_tests_properties(qd_convert_v1 PROPERTIES LABELS unit TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASSED  \\] 1 test")

# MPI backend: 3 ranks (rank 0 + 2 workers) on planar-arm MAP-Elites.
if(TARGET safeite::qd_mpi)
  add_executable(test_qd_mpi test_qd_mpi.cpp)
  target_link_libraries(test_qd_mpi PRIVATE safeite::qd_mpi safeite::options)
  add_test(NAME qd_mpi_planar_arm
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:test_qd_mpi>
            ${CMAKE_CURRENT_BINARY_DIR}/mpi_map.h5)
  set_tests_properties(qd_mpi_planar_arm PROPERTIES LABELS mpi TIMEOUT 120
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# scripts/map_heatmap.py on a synthetic 5-D map shaped like the crawler's (`map show --heatmap`):
# it draws. Its colours and layout are checked from the pixels on maps with known values by the
# ctest python_map_scripts (python/tests/test_map_scripts.py).
add_test(NAME qd_heatmap_script
  COMMAND sh -c "\"$<TARGET_FILE:qd_write_example_map>\" \"$1\" crawler5d && \"${SAFEITE_PYTHON}\" \"${PROJECT_SOURCE_DIR}/scripts/map_heatmap.py\" \"$1\" \"$2\" && test -s \"$2\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/crawler5d.h5 ${CMAKE_CURRENT_BINARY_DIR}/crawler5d.png)
set_tests_properties(qd_heatmap_script PROPERTIES LABELS unit TIMEOUT 120)

# The Voronoi heatmap of a CVT map (scipy.spatial.Voronoi), on a projection chosen by --dims: it
# draws. Its colours and regions are checked from the pixels, against the cells the archive assigns,
# by the ctest python_map_scripts (python/tests/test_map_scripts.py).
add_test(NAME qd_heatmap_script_cvt
  COMMAND sh -c "\"$<TARGET_FILE:qd_write_example_map>\" \"$1\" crawler5d_cvt && \"${SAFEITE_PYTHON}\" \"${PROJECT_SOURCE_DIR}/scripts/map_heatmap.py\" \"$1\" \"$2\" --dims safety,contact_left_arm && test -s \"$2\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/crawler5d_cvt.h5 ${CMAKE_CURRENT_BINARY_DIR}/crawler5d_cvt.png)
set_tests_properties(qd_heatmap_script_cvt PROPERTIES LABELS unit TIMEOUT 120)

# CMA-ES against python3-cmaes (Debian's implementation of the same tutorial): equal default
# parameters, statistically equal speed to 1e-8. Skipped (exit 77) without python3-cmaes.
add_executable(qd_cma_es_runs cma_es_runs.cpp)
target_link_libraries(qd_cma_es_runs PRIVATE safeite::qd safeite::options nlohmann_json::nlohmann_json)
target_include_directories(qd_cma_es_runs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME qd_cma_es_vs_python_cmaes
  COMMAND ${SAFEITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cmaes_reference.py $<TARGET_FILE:qd_cma_es_runs>)
set_tests_properties(qd_cma_es_vs_python_cmaes PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
