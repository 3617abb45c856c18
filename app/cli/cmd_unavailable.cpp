// A build without the network (-DSL_WITH_TORCH=OFF): its subcommands say so instead of failing
// to link.
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"

namespace app {
namespace {
[[noreturn]] int unavailable(const char* name) {
  throw std::runtime_error(std::string("'") + name +
                           "' needs the network, which this build leaves out (configured with -DSL_WITH_TORCH=OFF)");
}
}  // namespace

int cmd_pretrain_encoder(int, char**) { unavailable("pretrain-encoder"); }
int cmd_train(int, char**) { unavailable("train"); }
int cmd_eval(int, char**) { unavailable("eval"); }
int cmd_serve(int, char**) { unavailable("serve"); }
int cmd_ask(int, char**) { unavailable("ask"); }

}  // namespace app
