// libspatiallidar_net.so: every `spatiallidar` command that needs libtorch (pretrain-encoder,
// train, eval, ask, and the traces of `render --checkpoint`), behind the two entry points
// net_commands.cpp calls. Exceptions stop here and cross as a NetError (net_bridge.h).
#include <cstring>
#include <exception>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/net_bridge.h"
#include "model/io/module_loader.h"
#include "model/net/inference.h"
#include "model/net/tensor_cache.h"

namespace {

template <class F>
void guarded(app::NetError* err, F&& f) {
  try {
    f();
  } catch (const app::UsageError& e) {
    *err = {1, e.what()};
  } catch (const std::exception& e) {
    *err = {2, e.what()};
  }
}

}  // namespace

SL_MODULE_EXPORT int sl_net_command(const char* name, int argc, char** argv, app::NetError* err) {
  struct Entry {
    const char* name;
    int (*run)(int, char**);
  };
  static const Entry kEntries[] = {{"pretrain-encoder", app::cmd_pretrain_encoder},
                                   {"train", app::cmd_train},
                                   {"eval", app::cmd_eval},
                                   {"ask", app::cmd_ask},
                                   {"serve", app::cmd_serve}};
  int rc = 1;
  guarded(err, [&] {
    model::tensor_cache::install();  // flat memory over a long eval or training run
    for (const auto& e : kEntries)
      if (!std::strcmp(name, e.name)) {
        rc = e.run(argc, argv);
        return;
      }
    throw std::logic_error(std::string("libspatiallidar_net.so has no command '") + name + "'");
  });
  return rc;
}

SL_MODULE_EXPORT void sl_net_traces(const char* checkpoint, const model::Dataset* ds,
                                    const std::vector<app::NetTraceJob>* jobs, std::vector<model::Trace>* out,
                                    app::NetError* err) {
  guarded(err, [&] {
    model::tensor_cache::install();
    std::string ck = checkpoint;
    if (ck == "default") ck = model::default_checkpoint_path();
    model::InferenceSession session = model::InferenceSession::load(ck);
    out->reserve(jobs->size());
    for (const auto& j : *jobs) {
      if (!j.qa) throw app::UsageError("--checkpoint needs --qa and --id (or --ids of QA ids): a question to answer");
      model::Scene s = ds->keyframes[j.scene_index];
      model::load_points(s);
      session.encode(s);
      out->push_back(session.answer(j.qa->question, j.qa->id));
    }
  });
}
