#include "safeite/core/data_dir.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "build_dirs.hpp"
#include "safeite/core/error.hpp"

namespace safeite::data {
namespace {

struct LoadedImage {
  std::string path;  // resolved; "" when unknown
  bool executable = false;
};

bool is_directory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool is_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A folder holds safe-ite's data when it has the built-in robot.
bool holds_data(const std::string& dir) { return is_file(dir + "/configs/icub_crawler.yaml"); }

bool starts_with(const std::string& s, const std::string& prefix) {
  return !prefix.empty() && s.compare(0, prefix.size(), prefix) == 0 &&
         (s.size() == prefix.size() || s[prefix.size()] == '/');
}

// The absolute path with every symlink resolved, or "" when it does not exist.
std::string real_path(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (real == nullptr) return "";
  std::string resolved(real);
  std::free(real);
  return resolved;
}

// The file this code runs from. A shared module (the Python bindings) is named by its link map,
// the path it was loaded from; the main program's link map has no name, and dladdr gives only its
// argv[0] (a bare name when found on PATH), so the executable comes from /proc/self/exe, which
// holds however it was started (by name, a relative or absolute path, a symlink).
LoadedImage loaded_image() {
  Dl_info info{};
  link_map* map = nullptr;
  if (::dladdr1(reinterpret_cast<void*>(&loaded_image), &info, reinterpret_cast<void**>(&map),
                RTLD_DL_LINKMAP) != 0 &&
      map != nullptr && map->l_name != nullptr && map->l_name[0] != '\0') {
    return {real_path(map->l_name), false};
  }
  return {real_path("/proc/self/exe"), true};
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Where an installed image's data folder would be: beside an executable, <bin>/../share/safe-ite;
// for a module (<prefix>/lib/python3.X/dist-packages/safeite/_safeite.so, or any other Python
// folder under the prefix), <ancestor>/share/safe-ite of each folder above it, nearest first.
std::vector<std::string> installed_candidates(const LoadedImage& image) {
  if (image.path.empty()) return {};
  std::string folder = folder_of(image.path);
  if (image.executable) return {folder + "/" + build_dirs::kBinToData};
  std::vector<std::string> dirs;
  while (folder.size() > 1) {
    folder = folder_of(folder);  // "/a/b" -> "/a" -> "" (the root)
    dirs.push_back(folder + "/" + build_dirs::kPrefixToData);
  }
  return dirs;
}

// True for a program or module that runs from this build tree (its sources hold the data).
bool in_build_tree(const std::string& image) {
  if (!holds_data(build_dirs::kSourceDir)) return false;
  const std::string binary_dir = real_path(build_dirs::kBinaryDir);
  return starts_with(image, build_dirs::kBinaryDir) || starts_with(image, binary_dir);
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("SAFEITE_DATA_DIR"); env != nullptr && *env != '\0') return env;
  const LoadedImage image = loaded_image();
  if (!image.path.empty() && in_build_tree(image.path)) return build_dirs::kSourceDir;
  std::vector<std::string> tried = installed_candidates(image);
  tried.emplace_back(build_dirs::kInstallDataDir);
  tried.emplace_back(build_dirs::kSourceDir);
  std::string list;
  for (const auto& dir : tried) {
    if (holds_data(dir)) return dir;
    list += (list.empty() ? "" : ", ") + dir;
  }
  throw IoError("cannot find safe-ite's data folder (models, configs, experiments, scripts): looked in " +
                list + "; set SAFEITE_DATA_DIR to it");
}

std::string scripts_dir() {
  if (const char* env = std::getenv("SAFEITE_SCRIPTS_DIR"); env != nullptr && *env != '\0') return env;
  return data_dir() + "/scripts";
}

std::vector<std::string> builtin_names(const std::string& folder) {
  std::vector<std::string> names;
  const std::string dir = data_dir() + "/" + folder;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    const std::string ext = ".yaml";
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0 &&
        is_file(dir + "/" + name)) {
      names.push_back(name.substr(0, name.size() - ext.size()));
    }
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve(const std::string& argument, const std::string& folder, const std::string& what) {
  if (argument.empty() || is_file(argument) || is_directory(argument)) return argument;
  const bool bare = argument.find('/') == std::string::npos &&
                    (argument.size() < 5 || argument.compare(argument.size() - 5, 5, ".yaml") != 0);
  if (!bare) return argument;
  const std::string candidate = data_dir() + "/" + folder + "/" + argument + ".yaml";
  if (is_file(candidate)) return candidate;
  std::string known;
  for (const auto& n : builtin_names(folder)) known += (known.empty() ? "" : ", ") + n;
  throw InvalidArgument(what + ": '" + argument + "' is neither a file nor a built-in name (built-in: " +
                        (known.empty() ? "none" : known) + ")");
}

}  // namespace safeite::data
