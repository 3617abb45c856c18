// The network's side of `spatiallidar`, in the run-time module libspatiallidar_net.so
// (net_module.cpp), so commands that do not need libtorch never map it. The program calls
// these; each loads the module on first use (model/io/module_loader.h) and turns the
// module's reported error back into the exception main() prints (UsageError: exit 2,
// anything else: exit 1), exactly as when the commands were linked in.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/dataset.h"
#include "model/qa_record.h"
#include "model/trace.h"

namespace app {

// An error crossing the module boundary: kind 1 = UsageError, 2 = any other exception.
struct NetError {
  int kind = 0;
  std::string message;
};

// One figure of `render --checkpoint`: the keyframe and the question to answer on it
// (qa null: the module reports the usage error, after loading the checkpoint as before).
struct NetTraceJob {
  size_t scene_index = 0;
  const model::QaRecord* qa = nullptr;
};

// Runs subcommand `name` (pretrain-encoder, train, eval, ask) with the arguments after it.
int run_net_command(const char* name, int argc, char** argv);

// Traces of `jobs` from `checkpoint` ("default" = the shipped model), one session with each
// scan encoded once; traces[i] belongs to jobs[i].
std::vector<model::Trace> net_traces(const std::string& checkpoint, const model::Dataset& ds,
                                     const std::vector<NetTraceJob>& jobs);

}  // namespace app
