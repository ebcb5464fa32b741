#include "safeite/ite/trial_log_reader.hpp"

#include <utility>

#include "safeite/core/error.hpp"

namespace safeite::ite {

using nlohmann::json;

TrialLogReader::TrialLogReader(std::string path, OnBadLine on_bad_line)
    : path_(std::move(path)), on_bad_line_(on_bad_line) {}

void TrialLogReader::feed(std::string_view bytes) {
  std::size_t start = 0;
  if (!partial_.empty()) {
    const std::size_t eol = bytes.find('\n');
    if (eol == std::string_view::npos) {
      partial_.append(bytes);
      return;
    }
    partial_.append(bytes.substr(0, eol));
    const std::string line = std::exchange(partial_, std::string());
    take_line(line);
    start = eol + 1;
  }
  for (std::size_t eol; (eol = bytes.find('\n', start)) != std::string_view::npos; start = eol + 1) {
    take_line(bytes.substr(start, eol - start));
  }
  partial_.assign(bytes.substr(start));
}

void TrialLogReader::finish() {
  if (!partial_.empty()) {
    // Only the last line can lack its newline, and only after a crash mid-write.
    contents_.truncated_last_line = true;
    contents_.warning = path_ + ": line " + std::to_string(line_number_ + 1) + " is incomplete (" +
                        std::to_string(partial_.size()) +
                        " bytes without a newline, a crash mid-write?); ignored";
  }
  if (!has_header() && on_bad_line_ == OnBadLine::kThrow) {
    throw IoError(path_ + ": not a trial log: it has no complete header line");
  }
}

void TrialLogReader::drop_partial_line(const std::string& why) {
  partial_.clear();
  if (problems_.size() < kMaxProblems) problems_.push_back(why);
}

void TrialLogReader::bad_line(const std::string& problem) {
  const std::string where = "line " + std::to_string(line_number_) + ": ";
  if (on_bad_line_ == OnBadLine::kThrow) throw IoError(path_ + ": " + where + problem);
  if (problems_.size() < kMaxProblems) problems_.push_back(where + problem);
}

void TrialLogReader::take_line(std::string_view text) {
  ++line_number_;
  contents_.valid_bytes += text.size() + 1;
  json line;
  try {
    line = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    return bad_line(std::string("corrupt line (not JSON): ") + e.what());
  }
  try {
    take_object(std::move(line));
  } catch (const InvalidArgument& e) {
    bad_line(e.what());
  } catch (const std::exception& e) {
    if (on_bad_line_ == OnBadLine::kThrow) throw;
    bad_line(e.what());
  }
}

// The rules of a line, in the order a log is written: InvalidArgument for a line that breaks one.
void TrialLogReader::take_object(json line) {
  if (!line.is_object() || !line.contains("type") || !line["type"].is_string()) {
    throw InvalidArgument("a log line must be a JSON object with a string \"type\"");
  }
  const std::string type = line["type"].get<std::string>();
  const bool known = type == "header" || type == "trial" || type == "summary" || type == "revalidation";
  if (!known && on_bad_line_ == OnBadLine::kSkip) return;  // a newer writer's additions
  if (!has_header()) {
    if (type != "header")
      throw InvalidArgument("the first line must be the header, got a \"" + type + "\" line");
    contents_.header = header_from_json(line);
    header_line_ = std::move(line);
  } else if (type == "revalidation") {
    take_rerun(std::move(line));
  } else if (contents_.summary) {
    throw InvalidArgument("a \"" + type +
                          "\" line after the summary (only the re-validation's lines follow the summary)");
  } else if (type == "trial") {
    TrialRecord record = trial_from_json(line);
    const int expected = static_cast<int>(contents_.trials.size()) + 1;
    if (record.trial != expected) {
      throw InvalidArgument("trial " + std::to_string(record.trial) + " where trial " +
                            std::to_string(expected) +
                            " was expected (trial numbers are consecutive from 1)");
    }
    contents_.trials.push_back(std::move(record));
    trial_lines_.push_back(std::move(line));
  } else if (type == "summary") {
    line.erase("type");
    contents_.summary = std::move(line);
  } else if (type == "header") {
    throw InvalidArgument("a second header line (the header is the first line, once)");
  } else {
    throw InvalidArgument("unknown line type \"" + type +
                          "\" (expected header, trial, summary or revalidation)");
  }
}

// A re-run of the run's recommended gait: after the summary, numbered from 1, of a safe trial of the log,
// within the header's plan (if it has one: logs from before re-validation do not).
void TrialLogReader::take_rerun(json line) {
  if (!contents_.summary) {
    throw InvalidArgument("a \"revalidation\" line before the summary (re-runs follow the trials' summary)");
  }
  RerunRecord record = rerun_from_json(line);
  const int expected = static_cast<int>(contents_.reruns.size()) + 1;
  if (record.rerun != expected) {
    throw InvalidArgument("re-run " + std::to_string(record.rerun) + " where re-run " +
                          std::to_string(expected) + " was expected (re-run numbers are consecutive from 1)");
  }
  const auto& trials = contents_.trials;
  if (record.trial > static_cast<int>(trials.size()) ||
      !trials[static_cast<std::size_t>(record.trial - 1)].safe ||
      trials[static_cast<std::size_t>(record.trial - 1)].cell != record.cell) {
    throw InvalidArgument("re-run " + std::to_string(record.rerun) + " is of trial " +
                          std::to_string(record.trial) + ", cell " + std::to_string(record.cell) +
                          ", which is not a safe trial of this log");
  }
  if (!contents_.reruns.empty() && contents_.reruns.front().trial != record.trial) {
    throw InvalidArgument("re-run " + std::to_string(record.rerun) + " is of trial " +
                          std::to_string(record.trial) + ", re-run 1 of trial " +
                          std::to_string(contents_.reruns.front().trial) + " (a run re-runs one gait)");
  }
  if (const auto& plan = contents_.header.revalidation) {
    if (record.rerun > plan->total()) {
      throw InvalidArgument("re-run " + std::to_string(record.rerun) + " beyond the header's plan (" +
                            plan->text() + ")");
    }
    if (record.noise != plan->is_noisy(record.rerun)) {
      throw InvalidArgument("re-run " + std::to_string(record.rerun) + " is " +
                            (record.noise ? "noisy" : "noise-free") + ", the header's plan (" + plan->text() +
                            ") makes it " + (record.noise ? "noise-free" : "noisy"));
    }
  }
  contents_.reruns.push_back(std::move(record));
  rerun_lines_.push_back(std::move(line));
}

}  // namespace safeite::ite
