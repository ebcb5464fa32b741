#pragma once
// A typed task farm over MPI ranks (target safeite::qd_mpi), the counterpart of the threads'
// ThreadTaskFarm (safeite/core/task_farm.hpp): rank 0 hands tasks to the worker ranks, a chunk at
// a time to whichever worker is free (dynamic scheduling), each worker runs the function and sends
// the results back, and rank 0 puts them in task order. qd::MpiEvaluator (solutions in,
// evaluations out) and the experiment's runs (a run index in, what the run did out) are built on it.
//
//   MpiTaskFarm<std::uint64_t, Outcome> farm(MPI_COMM_WORLD, function);
//   if (!farm.is_root()) { farm.serve(); return; }     // workers
//   farm.run(tasks, 0, results);                        // rank 0, as often as needed
//   farm.shutdown();
//
// Tasks and results cross the wire through MpiCodec<T>: provided here for integers, enums,
// doubles, std::vector<double> and std::string; specialise it for other types.

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/qd/mpi_session.hpp"

namespace safeite::qd {

// A message being written: values are copied bit for bit, so doubles arrive unchanged.
class MpiWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const char*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  std::vector<char>& bytes() { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<char> bytes_;
};

// A message being read; Error("MPI task farm: truncated message") past its end.
class MpiReader {
 public:
  explicit MpiReader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    get_bytes(&v, sizeof(T));
    return v;
  }
  void get_bytes(void* out, std::size_t n) {
    if (pos_ + n > bytes_.size()) throw Error("MPI task farm: truncated message");
    if (n > 0) std::memcpy(out, &bytes_[pos_], n);
    pos_ += n;
  }

 private:
  const std::vector<char>& bytes_;
  std::size_t pos_ = 0;
};

// How a T crosses the wire: put(writer, value) and get(reader, value).
template <class T, class Enable = void>
struct MpiCodec;

template <class T>
struct MpiCodec<T, std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>>> {
  static void put(MpiWriter& w, const T& v) { w.put(v); }
  static void get(MpiReader& r, T& v) { v = r.get<T>(); }
};

template <>
struct MpiCodec<std::vector<double>> {
  static void put(MpiWriter& w, const std::vector<double>& v) {
    w.put<std::uint64_t>(v.size());
    w.put_bytes(v.data(), v.size() * sizeof(double));
  }
  static void get(MpiReader& r, std::vector<double>& v) {
    v.resize(r.get<std::uint64_t>());
    r.get_bytes(v.data(), v.size() * sizeof(double));
  }
};

template <>
struct MpiCodec<std::string> {
  static void put(MpiWriter& w, const std::string& s) {
    w.put<std::uint64_t>(s.size());
    w.put_bytes(s.data(), s.size());
  }
  static void get(MpiReader& r, std::string& s) {
    s.resize(r.get<std::uint64_t>());
    r.get_bytes(s.data(), s.size());
  }
};

// The untyped protocol under MpiTaskFarm: chunks of tasks out, chunks of results (or one failure)
// back. Messages: work {slot, first index, count, tasks...}, result {slot, count, results...},
// failure {slot, count, failed index, message}, stop {}.
class MpiFarmProtocol {
 public:
  // Rank 0: writes task i of the batch.
  using PutTask = std::function<void(std::size_t i, MpiWriter&)>;
  // Rank 0: reads the result of task i of the batch.
  using GetResult = std::function<void(std::size_t i, MpiReader&)>;
  // Workers: reads one task, runs it as number `index`, writes its result.
  using Handle = std::function<void(std::uint64_t index, MpiReader&, MpiWriter&)>;

  // Collective over `comm`. `chunk` >= 1: tasks per message. `noun` names a task in errors.
  MpiFarmProtocol(MPI_Comm comm, std::size_t chunk, std::string noun);
  ~MpiFarmProtocol();
  MpiFarmProtocol(const MpiFarmProtocol&) = delete;
  MpiFarmProtocol& operator=(const MpiFarmProtocol&) = delete;

  bool is_root() const { return rank_ == 0; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  int workers() const { return size_ - 1; }

  // Rank 0: runs tasks first_index .. first_index + n - 1 on the workers. If a task throws, the
  // other results of the batch are still collected (so the protocol stays in step), then
  // Error("MPI worker rank R failed on <noun> I: <what>") is thrown; the workers keep serving.
  void run(std::size_t n, std::uint64_t first_index, const PutTask& put_task, const GetResult& get_result);
  // StateError unless this is rank 0 and shutdown() has not been called.
  void check_can_run() const;
  // Workers: until rank 0 sends the stop message.
  void serve(const Handle& handle);
  // Rank 0: tells every worker to return from serve(). Idempotent.
  void shutdown();

 private:
  MPI_Comm comm_;
  std::size_t chunk_;
  std::string noun_;
  int rank_ = 0;
  int size_ = 1;
  bool shut_down_ = false;
};

template <class Task, class Result>
class MpiTaskFarm {
 public:
  // `index`: the task's number (run()'s first_index + its position).
  using Function = std::function<Result(const Task& task, std::uint64_t index)>;

  // Collective over `comm`: every rank constructs one with the same chunk (>= 1; larger amortises
  // latency for cheap tasks, smaller balances load for slow ones). `noun` names a task in errors.
  MpiTaskFarm(MPI_Comm comm, Function function, std::size_t chunk = 1, std::string noun = "task")
      : function_(std::move(function)), protocol_(comm, chunk, std::move(noun)) {
    if (!function_) throw InvalidArgument("MpiTaskFarm: empty task function");
  }

  bool is_root() const { return protocol_.is_root(); }
  int rank() const { return protocol_.rank(); }
  int workers() const { return protocol_.workers(); }

  // Rank 0 only (StateError elsewhere or after shutdown): results[i] = function(tasks[i],
  // first_index + i). With no worker rank, rank 0 runs the tasks itself. `results` is resized; its
  // elements may be reused.
  void run(const std::vector<Task>& tasks, std::uint64_t first_index, std::vector<Result>& results) {
    protocol_.check_can_run();
    results.resize(tasks.size());
    if (protocol_.workers() == 0) {
      for (std::size_t i = 0; i < tasks.size(); ++i) results[i] = function_(tasks[i], first_index + i);
      return;
    }
    protocol_.run(
        tasks.size(), first_index, [&](std::size_t i, MpiWriter& w) { MpiCodec<Task>::put(w, tasks[i]); },
        [&](std::size_t i, MpiReader& r) { MpiCodec<Result>::get(r, results[i]); });
  }

  // Worker ranks: run tasks until rank 0 calls shutdown().
  void serve() {
    Task task{};
    protocol_.serve([&](std::uint64_t index, MpiReader& in, MpiWriter& out) {
      MpiCodec<Task>::get(in, task);
      MpiCodec<Result>::put(out, function_(task, index));
    });
  }

  void shutdown() { protocol_.shutdown(); }

 private:
  Function function_;
  MpiFarmProtocol protocol_;
};

}  // namespace safeite::qd
