#pragma once
// Durable trial logs: append-only JSON lines, one header line, one line per
// trial (each fsynced before the next trial starts), a summary line once the
// trials are over, then one "revalidation" line per re-run of the recommended
// gait (each fsynced too; none when the header's plan has none). A crash can
// only cut the last line; the reader ignores such a
// line (and says so), the resume truncates it away. Anything else that does
// not parse is corruption: an IoError naming the file and line number.
//
//   {"type": "header", "format": "safe-ite-trial-log", "version": 1, "map_hash": ..., "algorithm": ...,
//    "config": {...} | "yaml text", "seed": N, "start_time": ..., "software_version": ..., "robot": ...,
//    "extra": {}}
//   {"type": "trial", "trial": 1, "cell": 42, "params": [...], "descriptor": [...],
//    "predictions": {"speed": {"mean": m, "sigma": s}, ...}, "acquisition": a, "ok": true,
//    "speed": v, "safety": [...], "safe": true, "message": "", "wall_time": t[, "extra": {...}]}
//   {"type": "summary", ...}
//   {"type": "revalidation", "rerun": 1, "noise": true, "trial": 17, "cell": 42, "ok": true, "speed": v,
//    "safety": [...], "safe": true, "message": "", "wall_time": t}

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/io.hpp"
#include "safeite/ite/trial_log_reader.hpp"
#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

// Reads and validates a whole log (TrialLogReader, kThrow): header first, trial
// numbers consecutive from 1, types and finite numbers, nothing after a summary.
// Throws IoError "<path>: line N: <problem>" for anything but a partial last line.
TrialLogContents read_trial_log(const std::string& path);

// Whether a log is finished: it has its summary and, if a trial was safe, every re-run of its plan
// (the header's; `plan_if_absent` for a log written before re-validation existed).
bool log_is_finished(const TrialLogContents& contents, const RevalidationPlan& plan_if_absent);

class TrialLogWriter {
 public:
  struct Resumed;

  // Starts a new log with `header`. Refuses a file that exists and is not
  // empty unless `overwrite` (an old run is never clobbered by accident).
  static TrialLogWriter create(const std::string& path, const LogHeader& header, bool overwrite = false);
  // Continues an interrupted run: reads the log, checks its header against
  // `expected` (map hash, algorithm, seed, config, re-validation plan; IoError
  // saying what differs), refuses a finished log (StateError: it has its summary
  // and every re-run of its plan: the header's, or `expected`'s for a log from
  // before re-validation), cuts a partial last line, and appends after the
  // recorded trials (returned for replay) or, once the summary is written,
  // after the recorded re-runs.
  static Resumed resume(const std::string& path, const LogHeader& expected);

  TrialLogWriter(TrialLogWriter&&) noexcept;
  TrialLogWriter& operator=(TrialLogWriter&&) noexcept;
  ~TrialLogWriter();

  // Appends one trial and fsyncs it. Its number must be next_trial()
  // (InvalidArgument otherwise); StateError after the summary.
  void append_trial(const TrialRecord& record);
  // Appends the summary line of the trials (a JSON object; "type" is added). After it, only re-runs.
  void append_summary(const nlohmann::json& summary);
  // Appends one re-run after the summary and fsyncs it. Its number must be next_rerun()
  // (InvalidArgument otherwise); StateError before the summary.
  void append_rerun(const RerunRecord& record);

  int next_trial() const { return next_trial_; }
  int next_rerun() const { return next_rerun_; }
  bool has_summary() const { return finished_; }
  const std::string& path() const { return writer_.path(); }
  void close();

 private:
  TrialLogWriter(io::JsonLinesWriter writer, int lock_fd, int next_trial, bool finished = false,
                 int next_rerun = 1);
  io::JsonLinesWriter writer_;
  int lock_fd_ = -1;  // holds an exclusive flock so two runs never append to one log
  int next_trial_ = 1;
  bool finished_ = false;  // the summary is written
  int next_rerun_ = 1;
};

struct TrialLogWriter::Resumed {
  TrialLogWriter writer;
  TrialLogContents contents;  // what was recorded before (the trials to replay into the models; with a
                              // summary, the trials are over and only re-runs are missing)
};

}  // namespace safeite::ite
