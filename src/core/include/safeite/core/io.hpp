#pragma once
// File helpers: whole-file reads, atomic writes (temp file, fsync, rename),
// durable append-only JSON-lines logs, and content hashes.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace safeite::io {

// Reads a whole file; throws IoError naming the path.
std::string read_file(const std::string& path);

// Writes `content` to `path` so that a reader sees either the old file or the
// complete new one, even after a crash: write to "<path>.tmp.<pid>", fsync,
// rename over `path`, fsync the directory.
void atomic_write_file(const std::string& path, std::string_view content);

// Calls fsync on an open file descriptor's file and on the directory of `path`.
void fsync_directory_of(const std::string& path);

// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ" (map metadata, trial logs), or the time that
// SOURCE_DATE_EPOCH names (seconds since 1970), so that reruns can write identical files.
std::string utc_timestamp();

bool file_exists(const std::string& path);
// Creates a directory and its parents (no error if it exists).
void make_directories(const std::string& path);
// The directory part of a path ("." if none).
std::string parent_directory(const std::string& path);

// FNV-1a 64-bit hash of bytes, as 16 lowercase hex digits. Used to fingerprint
// robot models and configs; not a cryptographic hash.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);
std::string hex64(std::uint64_t value);

// Append-only JSON-lines file. Each append() writes one line and, when
// `durable`, fsyncs it before returning, so a crash never loses a line that
// append() returned from.
class JsonLinesWriter {
 public:
  JsonLinesWriter() = default;
  JsonLinesWriter(const std::string& path, bool truncate, bool durable = true);
  ~JsonLinesWriter();
  JsonLinesWriter(const JsonLinesWriter&) = delete;
  JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;
  JsonLinesWriter(JsonLinesWriter&& other) noexcept;
  JsonLinesWriter& operator=(JsonLinesWriter&& other) noexcept;

  void append(const nlohmann::json& line);
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  void close();

 private:
  int fd_ = -1;
  bool durable_ = true;
  std::string path_;
};

}  // namespace safeite::io
