#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace fs = std::filesystem;
using namespace safeite;

TEST(Io, AtomicWriteReplacesAndLeavesNoTemp) {
  const auto dir = fs::temp_directory_path() / ("safeite_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "f.txt").string();
  io::atomic_write_file(path, "one");
  io::atomic_write_file(path, "two");
  EXPECT_EQ(io::read_file(path), "two");
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(io::atomic_write_file((dir / "no/such/dir/f").string(), "x"), IoError);
  EXPECT_THROW(io::read_file((dir / "missing").string()), IoError);
  fs::remove_all(dir);
}

TEST(Io, JsonLinesAppendsOneLinePerCall) {
  const std::string path =
      (fs::temp_directory_path() / ("safeite_jl_" + std::to_string(::getpid()))).string();
  {
    io::JsonLinesWriter w(path, true);
    w.append({{"a", 1}});
    w.append({{"b", 2}});
  }
  {
    io::JsonLinesWriter w(path, false);
    w.append({{"c", 3}});
  }
  EXPECT_EQ(io::read_file(path), "{\"a\":1}\n{\"b\":2}\n{\"c\":3}\n");
  std::remove(path.c_str());
}

TEST(Io, HashIsStable) {
  EXPECT_EQ(io::hex64(io::fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(io::hex64(io::fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_NE(io::fnv1a64("model A"), io::fnv1a64("model B"));
}

// Reproducible files: SOURCE_DATE_EPOCH fixes the timestamp; a malformed value is not a crash.
TEST(Io, SourceDateEpochFixesTheTimestamp) {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  EXPECT_EQ(io::utc_timestamp(), "2023-11-14T22:13:20Z");
  ::setenv("SOURCE_DATE_EPOCH", "0", 1);
  EXPECT_EQ(io::utc_timestamp(), "1970-01-01T00:00:00Z");
  for (const char* bad : {"soon", "-5", "12x", "99999999999999999999"}) {
    ::setenv("SOURCE_DATE_EPOCH", bad, 1);
    const std::string now = io::utc_timestamp();
    EXPECT_EQ(now.size(), 20u) << bad;
    EXPECT_NE(now, "1970-01-01T00:00:00Z") << bad;
  }
  ::unsetenv("SOURCE_DATE_EPOCH");
}
