# safeite::qd: quality-diversity (grid and CVT archives, MAP-Elites, variation, archive files).
# Never includes MuJoCo or MPI. Archive files use the serial HDF5 C++ API.
# HDF5 is found in cmake/SafeIteDependencies.cmake.
safeite_add_library(NAME qd
  SOURCES archive_config.cpp archive.cpp cvt.cpp bucket_grid.cpp variation.cpp evaluator.cpp map_elites.cpp planar_arm.cpp
          run.cpp stats_writer.cpp archive_file.cpp planar_arm_benchmark.cpp
          map_summary.cpp cvt_benchmark.cpp cma_es.cpp
          state_bag.cpp threshold_archive.cpp emitter_config.cpp variation_emitter.cpp cma_emitter.cpp scheduler.cpp
          h5_state_bag.cpp
  DEPS safeite::core Eigen3::Eigen)
# Paths rather than imported targets, so that consumers in other directories link without
# calling find_package(HDF5) themselves.
target_include_directories(safeite_qd PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(safeite_qd PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(safeite_qd PRIVATE ${HDF5_LIBRARIES})
# nanoflann is header-only and used in src/qd/cvt.cpp alone: build-time only, so that the
# installed package's consumers need not find it.
target_link_libraries(safeite_qd PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann>)

if(SAFEITE_WITH_MPI AND TARGET MPI::MPI_CXX)
  add_subdirectory(mpi)
endif()
