#pragma once
// The dashboard's web assets (assets/ in the source tree), embedded into the binary at build time
// by embed_assets.cmake so that the page works without any network access or installed data.

#include <cstddef>
#include <string>

namespace safeite::dashboard {

struct Asset {
  const char* name;  // relative to assets/, e.g. "index.html", "vendor/vega.min.js"
  const char* type;  // MIME type
  const char* data;
  std::size_t size;
};

// The asset of exactly this name, or nullptr: names are looked up, never turned into paths.
const Asset* find_asset(const std::string& name);

}  // namespace safeite::dashboard
