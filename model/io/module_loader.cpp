// dlopen of this project's run-time modules (see module_loader.h for where they are found).
#include "model/io/module_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <system_error>

// CMake defines both for sl_model (model/io/CMakeLists.txt); a build that compiles the
// loader sources alone (fuzz/) looks next to the program and in the default install layout.
#ifndef SL_MODULE_REL_INSTALL_DIR
#define SL_MODULE_REL_INSTALL_DIR "../lib/spatiallidar"
#endif

namespace model::io {
namespace fs = std::filesystem;

std::vector<std::string> module_search_dirs() {
  if (const char* env = std::getenv("SL_MODULE_DIR"); env && *env) return {env};
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path().string());
    dirs.push_back((exe.parent_path() / SL_MODULE_REL_INSTALL_DIR).lexically_normal().string());
  }
#if defined(SL_MODULE_BUILD_DIR) && defined(SL_BUILD_ROOT)
  // Only programs of the build tree (tests elsewhere in it) use the build tree's modules: an
  // installed program never picks up a module from a build folder.
  const std::string root = SL_BUILD_ROOT "/";
  if (!ec && exe.string().compare(0, root.size(), root) == 0) dirs.push_back(SL_MODULE_BUILD_DIR);
#endif
  return dirs;
}

void* module_symbol(const std::string& file, const std::string& what, const char* symbol) {
  // Handles stay open for the life of the process (a module is never unloaded).
  static std::mutex mu;
  static std::map<std::string, void*> handles;
  std::lock_guard<std::mutex> lk(mu);
  void*& handle = handles[file];
  if (!handle) {
    std::string looked;
    for (const std::string& dir : module_search_dirs()) {
      const fs::path path = fs::path(dir) / file;
      looked += (looked.empty() ? "" : ", ") + dir;
      if (!fs::exists(path)) continue;
      handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle)
        throw std::runtime_error("module " + file + " (" + what + ") cannot be loaded from " + path.string() + ": " +
                                 dlerror());
      break;
    }
    if (!handle)
      throw std::runtime_error("module " + file + " (" + what + ") not found (looked in " + looked +
                               "); it is built with the program when its libraries are installed (scripts/setup.sh)");
  }
  void* fn = dlsym(handle, symbol);
  if (!fn) throw std::runtime_error("module " + file + " (" + what + ") has no entry point " + symbol);
  return fn;
}

}  // namespace model::io
