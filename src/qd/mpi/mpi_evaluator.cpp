#include "safeite/qd/mpi_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <cstring>
#include <string>
#include <thread>

#include "safeite/core/error.hpp"

namespace safeite::qd {

namespace {

enum Tag : int { kWork = 1, kResult = 2, kFailure = 3, kStop = 4 };

// Little byte buffer: values are copied bit for bit, so doubles arrive unchanged.
class Packer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_doubles(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  std::vector<char>& bytes() { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<char> bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, &bytes_[pos_], sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void get_doubles(std::vector<double>& out) {
    const auto n = get<std::uint64_t>();
    need(n * sizeof(double));
    out.resize(n);
    if (n > 0) std::memcpy(out.data(), &bytes_[pos_], n * sizeof(double));
    pos_ += n * sizeof(double);
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(bytes_.begin() + pos_, bytes_.begin() + pos_ + n);
    pos_ += n;
    return s;
  }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > bytes_.size()) throw Error("MPI evaluator: truncated message");
  }
  const std::vector<char>& bytes_;
  std::size_t pos_ = 0;
};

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
    // Rank 0 failing (e.g. before its MpiEvaluator existed): release workers waiting in serve()
    // so that MPI_Finalize returns and the error message gets printed.
    for (int w = 1; w < size_; ++w) MPI_Send(nullptr, 0, MPI_BYTE, w, kStop, MPI_COMM_WORLD);
  }
  MPI_Finalize();
}

bool launched_by_mpi_launcher() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(var) != nullptr) return true;
  }
  return false;
}

MpiEvaluator::MpiEvaluator(MPI_Comm comm, EvaluationFunction function, std::size_t chunk)
    : comm_(comm), function_(std::move(function)), chunk_(chunk) {
  if (!function_) throw InvalidArgument("MpiEvaluator: empty evaluation function");
  if (chunk_ == 0) throw InvalidArgument("MpiEvaluator: chunk must be >= 1");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

MpiEvaluator::~MpiEvaluator() {
  if (is_root()) {
    try {
      shutdown();
    } catch (...) {
    }
  }
}

void MpiEvaluator::shutdown() {
  if (!is_root() || shut_down_) return;
  shut_down_ = true;
  const std::vector<char> empty;
  for (int w = 1; w < size_; ++w) send(empty, w, kStop, comm_);
}

void MpiEvaluator::evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                            std::vector<Evaluation>& results) {
  if (!is_root()) throw StateError("MpiEvaluator::evaluate: only rank 0 evaluates batches; workers call serve()");
  if (shut_down_) throw StateError("MpiEvaluator::evaluate: called after shutdown()");
  const std::size_t n = solutions.size();
  results.resize(n);
  if (size_ == 1) {
    for (std::size_t i = 0; i < n; ++i) results[i] = function_(solutions[i], first_eval_index + i);
    return;
  }
  Packer packer;
  std::size_t next = 0;
  auto send_chunk = [&](int worker) {
    const std::size_t count = std::min(chunk_, n - next);
    packer.clear();
    packer.put<std::uint64_t>(next);
    packer.put<std::uint64_t>(first_eval_index + next);
    packer.put<std::uint64_t>(count);
    for (std::size_t i = 0; i < count; ++i) packer.put_doubles(solutions[next + i]);
    send(packer.bytes(), worker, kWork, comm_);
    next += count;
  };
  int outstanding = 0;
  for (int w = 1; w < size_ && next < n; ++w) {
    send_chunk(w);
    ++outstanding;
  }
  std::string failure;
  std::vector<char> bytes;
  while (outstanding > 0) {
    const MPI_Status status = receive(bytes, MPI_ANY_SOURCE, MPI_ANY_TAG, comm_);
    --outstanding;
    Unpacker in(bytes);
    const auto first = in.get<std::uint64_t>();
    const auto count = in.get<std::uint64_t>();
    if (status.MPI_TAG == kFailure) {
      const auto failed_index = in.get<std::uint64_t>();
      if (failure.empty()) {
        failure = "MPI worker rank " + std::to_string(status.MPI_SOURCE) + " failed on evaluation " +
                  std::to_string(failed_index) + ": " + in.get_string();
      }
    } else {
      if (first + count > n) throw Error("MPI evaluator: result slots out of range");
      for (std::uint64_t i = 0; i < count; ++i) {
        Evaluation& r = results[first + i];
        r.valid = in.get<std::uint8_t>() != 0;
        r.objective = in.get<double>();
        in.get_doubles(r.descriptor);
        in.get_doubles(r.measures);
        r.reason = in.get_string();
      }
    }
    if (next < n && failure.empty()) {
      send_chunk(status.MPI_SOURCE);
      ++outstanding;
    }
  }
  if (!failure.empty()) throw Error(failure);
}

void MpiEvaluator::serve() {
  if (is_root()) throw StateError("MpiEvaluator::serve: rank 0 runs MAP-Elites; only workers serve");
  std::vector<char> bytes;
  std::vector<double> solution;
  Packer out;
  while (true) {
    const MPI_Status status = receive(bytes, 0, MPI_ANY_TAG, comm_);
    if (status.MPI_TAG == kStop) return;
    Unpacker in(bytes);
    const auto first = in.get<std::uint64_t>();
    const auto first_eval = in.get<std::uint64_t>();
    const auto count = in.get<std::uint64_t>();
    out.clear();
    out.put<std::uint64_t>(first);
    out.put<std::uint64_t>(count);
    bool failed = false;
    for (std::uint64_t i = 0; i < count && !failed; ++i) {
      in.get_doubles(solution);
      try {
        const Evaluation e = function_(solution, first_eval + i);
        out.put<std::uint8_t>(e.valid ? 1 : 0);
        out.put<double>(e.objective);
        out.put_doubles(e.descriptor);
        out.put_doubles(e.measures);
        out.put_string(e.reason);
      } catch (const std::exception& e) {
        out.clear();
        out.put<std::uint64_t>(first);
        out.put<std::uint64_t>(count);
        out.put<std::uint64_t>(first_eval + i);
        out.put_string(e.what());
        failed = true;
      }
    }
    send(out.bytes(), 0, failed ? kFailure : kResult, comm_);
  }
}

}  // namespace safeite::qd
