# safeite::qd_mpi: MPI evaluation backend of the QD library (header in src/qd/include).
safeite_add_library(NAME qd_mpi SOURCES mpi_evaluator.cpp DEPS safeite::qd MPI::MPI_CXX)
