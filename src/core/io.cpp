#include "safeite/core/io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "safeite/core/error.hpp"

namespace safeite::io {

namespace {
std::string errno_text() { return std::strerror(errno); }

void write_all(int fd, std::string_view data, const std::string& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(path + ": write failed: " + errno_text());
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}
}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open file for reading (does it exist?)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read failed");
  return buffer.str();
}

std::string parent_directory(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void fsync_directory_of(const std::string& path) {
  const int dfd = ::open(parent_directory(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void atomic_write_file(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(tmp + ": cannot create file: " + errno_text());
  try {
    write_all(fd, content, tmp);
    if (::fsync(fd) != 0) throw IoError(tmp + ": fsync failed: " + errno_text());
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp.c_str());
    throw IoError(path + ": cannot rename temporary file into place: " + why);
  }
  fsync_directory_of(path);
}

namespace {
// SOURCE_DATE_EPOCH (reproducible-builds.org): a fixed time for files that must be identical from
// one run to the next. A malformed value falls back to the clock with a warning, because this is
// read when a finished result is written, and refusing then would lose it.
bool source_date_epoch(std::time_t& out) {
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  const bool ok = errno == 0 && *end == '\0' && value >= 0 && value <= 253402300799LL;  // <= 9999-12-31
  if (!ok) {
    static std::atomic<bool> warned{false};
    if (!warned.exchange(true)) {
      std::fprintf(stderr,
                   "safe-ite: warning: SOURCE_DATE_EPOCH='%s' is not a number of seconds from 1970 to 9999; "
                   "using the current time\n",
                   text);
    }
    return false;
  }
  out = static_cast<std::time_t>(value);
  return true;
}
}  // namespace

std::string utc_timestamp() {
  std::time_t now = 0;
  if (!source_date_epoch(now)) now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool file_exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

void make_directories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw IoError(path + ": cannot create directory: " + ec.message());
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

JsonLinesWriter::JsonLinesWriter(const std::string& path, bool truncate, bool durable)
    : durable_(durable), path_(path) {
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) throw IoError(path + ": cannot open log for writing: " + errno_text());
  if (truncate && durable_) fsync_directory_of(path);
}

JsonLinesWriter::~JsonLinesWriter() { close(); }

JsonLinesWriter::JsonLinesWriter(JsonLinesWriter&& other) noexcept
    : fd_(other.fd_), durable_(other.durable_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

JsonLinesWriter& JsonLinesWriter::operator=(JsonLinesWriter&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    durable_ = other.durable_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

void JsonLinesWriter::append(const nlohmann::json& line) {
  if (fd_ < 0) throw StateError("JsonLinesWriter: append to a closed log");
  // One write() per line: with O_APPEND a crash leaves at most one partial last line.
  write_all(fd_, line.dump() + "\n", path_);
  if (durable_ && ::fsync(fd_) != 0) throw IoError(path_ + ": fsync failed: " + errno_text());
}

void JsonLinesWriter::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace safeite::io
