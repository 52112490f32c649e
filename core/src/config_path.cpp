#include "windpitch/config_path.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace windpitch {

std::vector<std::string> config_dirs() {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  if (const char* dir = std::getenv("WINDPITCH_CONFIG_DIR"); dir && *dir) dirs.emplace_back(dir);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path() / ".." / "share" / "windpitch" / "config").lexically_normal().string());
  // The same beside the shared library this code is in (libwindpitch_discon.so in a host such as OpenFAST).
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&config_dirs), &self) != 0 && self.dli_fname != nullptr) {
    const fs::path library = fs::absolute(self.dli_fname, ec);
    // (Not a private copy that is gone: windpitch sim --discon unlinks its copies once loaded.)
    if (!ec && library != exe && fs::is_regular_file(library, ec)) {
      dirs.push_back((library.parent_path() / ".." / "share" / "windpitch" / "config").lexically_normal().string());
    }
  }
#ifdef WINDPITCH_SOURCE_CONFIG_DIR
  dirs.emplace_back(WINDPITCH_SOURCE_CONFIG_DIR);
#endif
  return dirs;
}

std::string config_file(const std::string& relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(relative, ec)) return relative;
  for (const std::string& dir : config_dirs()) {
    const fs::path candidate = fs::path(dir) / relative;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
  }
  return relative;  // the loader reports it missing, by this name
}

}  // namespace windpitch
