// The network subcommands as the program sees them: forwarders into libspatiallidar_net.so.
#include <stdexcept>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/net_bridge.h"
#include "model/io/module_loader.h"

namespace app {
namespace {

void* net_symbol(const char* symbol) {
  return model::io::module_symbol("libspatiallidar_net.so", "SpatialLiDAR-LM on libtorch", symbol);
}

[[noreturn]] void rethrow(const NetError& err) {
  if (err.kind == 1) throw UsageError(err.message);
  throw std::runtime_error(err.message);
}

}  // namespace

int run_net_command(const char* name, int argc, char** argv) {
  using CommandFn = int(const char*, int, char**, NetError*);
  static CommandFn* const fn = reinterpret_cast<CommandFn*>(net_symbol("sl_net_command"));
  NetError err;
  const int rc = fn(name, argc, argv, &err);
  if (err.kind) rethrow(err);
  return rc;
}

std::vector<model::Trace> net_traces(const std::string& checkpoint, const model::Dataset& ds,
                                     const std::vector<NetTraceJob>& jobs) {
  using TracesFn = void(const char*, const model::Dataset*, const std::vector<NetTraceJob>*,
                        std::vector<model::Trace>*, NetError*);
  static TracesFn* const fn = reinterpret_cast<TracesFn*>(net_symbol("sl_net_traces"));
  std::vector<model::Trace> traces;
  NetError err;
  fn(checkpoint.c_str(), &ds, &jobs, &traces, &err);
  if (err.kind) rethrow(err);
  return traces;
}

int cmd_pretrain_encoder(int argc, char** argv) { return run_net_command("pretrain-encoder", argc, argv); }
int cmd_train(int argc, char** argv) { return run_net_command("train", argc, argv); }
int cmd_eval(int argc, char** argv) { return run_net_command("eval", argc, argv); }
int cmd_ask(int argc, char** argv) { return run_net_command("ask", argc, argv); }
int cmd_serve(int argc, char** argv) { return run_net_command("serve", argc, argv); }

}  // namespace app
