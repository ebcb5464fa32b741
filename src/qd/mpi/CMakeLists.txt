# safeite::qd_mpi: the MPI task farm and the MPI evaluation backend of the QD library (headers in
# src/qd/include).
safeite_add_library(NAME qd_mpi SOURCES mpi_task_farm.cpp mpi_evaluator.cpp DEPS safeite::qd MPI::MPI_CXX)
