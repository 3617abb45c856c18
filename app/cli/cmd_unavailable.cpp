// Subcommands whose part is not part of this build say so instead of failing to link.
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"

namespace app {
namespace {
[[noreturn]] int unavailable(const char* name) {
  throw std::runtime_error(std::string("'") + name + "' is not built in this configuration (missing: " +
                           SL_UNAVAILABLE + ")");
}
}  // namespace
#define SL_UNAVAILABLE_CMD(fn, name) \
  int fn(int, char**) { unavailable(name); }
#ifdef SL_MISSING_sim
SL_UNAVAILABLE_CMD(cmd_sim, "sim")
#endif
#ifdef SL_MISSING_info
SL_UNAVAILABLE_CMD(cmd_info, "info")
#endif
#ifdef SL_MISSING_qa
SL_UNAVAILABLE_CMD(cmd_qa, "qa")
#endif
#ifdef SL_MISSING_render
SL_UNAVAILABLE_CMD(cmd_render, "render")
#endif
#ifdef SL_MISSING_export_vtp
SL_UNAVAILABLE_CMD(cmd_export_vtp, "export-vtp")
#endif
#ifdef SL_MISSING_pretrain_encoder
SL_UNAVAILABLE_CMD(cmd_pretrain_encoder, "pretrain-encoder")
#endif
#ifdef SL_MISSING_train
SL_UNAVAILABLE_CMD(cmd_train, "train")
#endif
#ifdef SL_MISSING_eval
SL_UNAVAILABLE_CMD(cmd_eval, "eval")
#endif
#ifdef SL_MISSING_serve
SL_UNAVAILABLE_CMD(cmd_serve, "serve")
#endif
#ifdef SL_MISSING_ask
SL_UNAVAILABLE_CMD(cmd_ask, "ask")
#endif
#ifdef SL_MISSING_realism
SL_UNAVAILABLE_CMD(cmd_realism, "realism")
#endif
}  // namespace app
