// Run-time modules: the parts of the program that need a heavy library (libtorch, PCL,
// VTK) are shared objects loaded with dlopen the first time a command needs them, so a
// process that never needs them (`spatiallidar render`) never maps them. A module exports
// plain extern "C" entry points; the C++ types passed through them come from this
// project's headers, built by the same compiler in the same build.
//
// Where a module is looked for, first hit wins:
//   $SL_MODULE_DIR            when set, the only place looked (tests, relocated installs)
//   <dir of /proc/self/exe>   the build tree: modules sit next to `spatiallidar`
//   <dir of /proc/self/exe>/<relative path bin -> lib/spatiallidar>   an install
//   the build tree's module folder, compiled in   (only for programs inside the build tree)
#pragma once

#include <string>
#include <vector>

// Marks a module's entry points (modules are built with hidden visibility).
#define SL_MODULE_EXPORT extern "C" __attribute__((visibility("default")))

namespace model::io {

// The address of `symbol` in module `file` (e.g. "libspatiallidar_pcd.so"), loading the
// module on first use; `what` says in words what the module provides. Throws
// std::runtime_error naming the module, what it is for, every folder looked in and the
// loader's own message when the module is missing, cannot be loaded or lacks the symbol.
void* module_symbol(const std::string& file, const std::string& what, const char* symbol);

// The folders module_symbol looks in, in order.
std::vector<std::string> module_search_dirs();

}  // namespace model::io
