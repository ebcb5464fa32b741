#pragma once
// Helpers for the fuzz targets whose loaders read files: the input is written to a private
// directory in /dev/shm (memory, no disk wear) and loaded from there.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace safeite::fuzz {

// /dev/shm/safeite-fuzz-<name>-<pid>/ (created once, removed at exit).
inline const std::filesystem::path& scratch_dir(const std::string& name) {
  static const std::filesystem::path dir = [&] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    auto d = base / ("safeite-fuzz-" + name + "-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    static std::filesystem::path to_remove = d;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(to_remove, ec);
    });
    return d;
  }();
  return dir;
}

inline std::string write_input(const std::filesystem::path& path, const std::uint8_t* data,
                               std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

inline std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace safeite::fuzz
