#include "safeite/qd/mpi_task_farm.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>

namespace safeite::qd {

namespace {

enum Tag : int { kWork = 1, kResult = 2, kFailure = 3, kStop = 4 };

void send(const std::vector<char>& bytes, int dest, int tag, MPI_Comm comm) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, comm);
}

// Receives the next message matching (source, tag); returns its status. Waits by polling with a
// short sleep instead of a blocking MPI_Probe: OpenMPI busy-waits in blocking calls, so a waiting
// rank 0 would take a whole core from the workers when ranks share cores (measured: 3 ranks on 2
// cores ran 12% slower than 2 threads with MPI_Probe). The sleep is capped at 100 us, well below an
// evaluation of the crawler (about 10 ms).
MPI_Status receive(std::vector<char>& bytes, int source, int tag, MPI_Comm comm) {
  MPI_Status status;
  int ready = 0;
  MPI_Iprobe(source, tag, comm, &ready, &status);
  for (int pause_us = 2; !ready; pause_us = std::min(2 * pause_us, 100)) {
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
    MPI_Iprobe(source, tag, comm, &ready, &status);
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE);
  return status;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) throw StateError("MpiSession: MPI is already initialised");
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (std::uncaught_exceptions() > 0) {
    if (rank_ != 0) {
      // A worker failing outside serve() would leave rank 0 waiting for its results forever.
      std::fprintf(stderr, "safe-ite: MPI rank %d failed; aborting all ranks\n", rank_);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    // Rank 0 failing (e.g. before its farm existed): release workers waiting in serve() so that
    // MPI_Finalize returns and the error message gets printed.
    for (int w = 1; w < size_; ++w) MPI_Send(nullptr, 0, MPI_BYTE, w, kStop, MPI_COMM_WORLD);
  }
  MPI_Finalize();
}

MpiFarmProtocol::MpiFarmProtocol(MPI_Comm comm, std::size_t chunk, std::string noun)
    : comm_(comm), chunk_(chunk), noun_(std::move(noun)) {
  if (chunk_ == 0) throw InvalidArgument("MPI task farm: chunk must be >= 1");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

MpiFarmProtocol::~MpiFarmProtocol() {
  if (is_root()) {
    try {
      shutdown();
    } catch (...) {
    }
  }
}

void MpiFarmProtocol::shutdown() {
  if (!is_root() || shut_down_) return;
  shut_down_ = true;
  const std::vector<char> empty;
  for (int w = 1; w < size_; ++w) send(empty, w, kStop, comm_);
}

void MpiFarmProtocol::check_can_run() const {
  if (!is_root()) throw StateError("MPI task farm: only rank 0 hands out tasks; workers call serve()");
  if (shut_down_) throw StateError("MPI task farm: run() after shutdown()");
}

void MpiFarmProtocol::run(std::size_t n, std::uint64_t first_index, const PutTask& put_task,
                          const GetResult& get_result) {
  check_can_run();
  MpiWriter out;
  std::size_t next = 0;
  auto send_chunk = [&](int worker) {
    const std::size_t count = std::min(chunk_, n - next);
    out.clear();
    out.put<std::uint64_t>(next);
    out.put<std::uint64_t>(first_index + next);
    out.put<std::uint64_t>(count);
    for (std::size_t i = 0; i < count; ++i) put_task(next + i, out);
    send(out.bytes(), worker, kWork, comm_);
    next += count;
  };
  int outstanding = 0;
  for (int w = 1; w < size_ && next < n; ++w, ++outstanding) send_chunk(w);
  std::string failure;
  std::vector<char> bytes;
  while (outstanding > 0) {
    const MPI_Status status = receive(bytes, MPI_ANY_SOURCE, MPI_ANY_TAG, comm_);
    --outstanding;
    MpiReader in(bytes);
    const auto slot = in.get<std::uint64_t>();
    const auto count = in.get<std::uint64_t>();
    if (status.MPI_TAG == kFailure) {
      const auto failed_index = in.get<std::uint64_t>();
      std::string what;
      MpiCodec<std::string>::get(in, what);
      if (failure.empty()) {
        failure = "MPI worker rank " + std::to_string(status.MPI_SOURCE) + " failed on " + noun_ + " " +
                  std::to_string(failed_index) + ": " + what;
      }
    } else {
      if (slot + count > n) throw Error("MPI task farm: result slots out of range");
      for (std::uint64_t i = 0; i < count; ++i) get_result(slot + i, in);
    }
    if (next < n && failure.empty()) {
      send_chunk(status.MPI_SOURCE);
      ++outstanding;
    }
  }
  if (!failure.empty()) throw Error(failure);
}

void MpiFarmProtocol::serve(const Handle& handle) {
  if (is_root()) throw StateError("MPI task farm: rank 0 hands out tasks; only workers serve");
  std::vector<char> bytes;
  MpiWriter out;
  while (true) {
    const MPI_Status status = receive(bytes, 0, MPI_ANY_TAG, comm_);
    if (status.MPI_TAG == kStop) return;
    MpiReader in(bytes);
    const auto slot = in.get<std::uint64_t>();
    const auto first = in.get<std::uint64_t>();
    const auto count = in.get<std::uint64_t>();
    out.clear();
    out.put<std::uint64_t>(slot);
    out.put<std::uint64_t>(count);
    bool failed = false;
    for (std::uint64_t i = 0; i < count && !failed; ++i) {
      try {
        handle(first + i, in, out);
      } catch (const std::exception& e) {
        out.clear();
        out.put<std::uint64_t>(slot);
        out.put<std::uint64_t>(count);
        out.put<std::uint64_t>(first + i);
        MpiCodec<std::string>::put(out, e.what());
        failed = true;
      }
    }
    send(out.bytes(), 0, failed ? kFailure : kResult, comm_);
  }
}

}  // namespace safeite::qd
