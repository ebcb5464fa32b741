#include "safeite/core/data_dir.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>

#include "build_dirs.hpp"
#include "safeite/core/error.hpp"

namespace safeite::data {
namespace {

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

// The file this code was loaded from: the executable, or the shared module (Python bindings).
std::string loaded_image() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&loaded_image), &info) == 0 || info.dli_fname == nullptr) return "";
  char* real = ::realpath(info.dli_fname, nullptr);
  if (real == nullptr) return "";
  std::string path(real);
  std::free(real);
  return path;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("SAFEITE_DATA_DIR"); env != nullptr && *env != '\0') return env;
  const std::string image = loaded_image();
  if (starts_with(image, build_dirs::kBinaryDir) && holds_data(build_dirs::kSourceDir))
    return build_dirs::kSourceDir;
  std::vector<std::string> tried;
  if (!image.empty()) tried.push_back(folder_of(image) + "/" + build_dirs::kBinToData);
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
