#include "safeite/dashboard/log_follower.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace safeite::dashboard {

namespace {

constexpr std::size_t kPrefixBytes = 256;
constexpr std::uint64_t kMaxReadPerPoll = 64ull << 20;  // a huge log is read over several polls
constexpr std::size_t kMaxLine = 16u << 20;             // a longer "line" is not a trial log

// Reads [offset, offset + n) of an open file; short only at end of file.
std::string read_at(int fd, std::uint64_t offset, std::uint64_t n) {
  std::string out(static_cast<std::size_t>(n), '\0');
  std::size_t got = 0;
  while (got < out.size()) {
    const ssize_t r = ::pread(fd, out.data() + got, out.size() - got, static_cast<off_t>(offset + got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got += static_cast<std::size_t>(r);
  }
  out.resize(got);
  return out;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

LogFollower::LogFollower(std::string path) : path_(std::move(path)), state_(path_) {}

void LogFollower::reset(bool exists) {
  const std::uint64_t generation = state_.generation + 1;
  state_ = LogState(path_);
  state_.generation = generation;
  state_.exists = exists;
  offset_ = 0;
  inode_ = device_ = 0;
  prefix_.clear();
}

bool LogFollower::poll() {
  Fd f;
  f.fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (f.fd < 0 || ::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (!state_.exists && state_.generation > 0) return false;
    reset(false);
    return true;
  }
  bool changed = false;
  const auto size = static_cast<std::uint64_t>(st.st_size);
  const bool replaced = state_.exists && (st.st_ino != inode_ || st.st_dev != device_);
  bool rewritten = size < offset_;
  if (!rewritten && !prefix_.empty()) rewritten = read_at(f.fd, 0, prefix_.size()) != prefix_;
  if (!state_.exists || replaced || rewritten) {
    reset(true);
    inode_ = st.st_ino;
    device_ = st.st_dev;
    changed = true;
  }
  if (size <= offset_) return changed;
  const std::string chunk = read_at(f.fd, offset_, std::min(size - offset_, kMaxReadPerPoll));
  if (prefix_.size() < kPrefixBytes && offset_ == prefix_.size()) {
    prefix_ += chunk.substr(0, kPrefixBytes - prefix_.size());
  }
  offset_ += chunk.size();
  state_.log.feed(chunk);
  if (state_.log.partial_bytes() > kMaxLine) {
    state_.log.drop_partial_line("a line longer than 16 MiB: the rest of the file is ignored");
    offset_ = size;
  }
  return changed || !chunk.empty();
}

}  // namespace safeite::dashboard
