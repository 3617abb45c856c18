// What answers live in the studio, behind one interface: the built-in checkpoint (in this
// process) or a backend (a child process, docs/backend.md). The panels never ask which: a
// LiveWorker (live_worker.h) calls these on its own thread, so every call may block.
#pragma once

#include <memory>
#include <string>

#include "app/studio/backend_client.h"
#include "app/studio/live_model.h"
#include "model/scene.h"

namespace app {

class LiveSource {
 public:
  virtual ~LiveSource() = default;
  // Gets ready to answer (a backend: starts the child and says hello). Throws with the reason.
  virtual void start() {}
  // What the live panel names, e.g. "spatiallidar_lm (prl_keype)".
  virtual std::string description() const = 0;
  // Throws LiveError (unknown words) or std::runtime_error; `scene` holds its points.
  virtual LiveAnswer answer(const model::Scene& scene, const std::string& question, const std::string& qa_id) = 0;
  // Only a backend can be restarted (and interrupted: the checkpoint's answer runs to its end).
  virtual bool restartable() const { return false; }
  virtual void restart() {}
  virtual void interrupt() {}  // any thread; holds until clear_interrupt()
  virtual void clear_interrupt() {}
};

// A loaded checkpoint (LiveModel::load) answering in this process.
std::unique_ptr<LiveSource> make_checkpoint_source(LiveModel model);

// A backend answering through the protocol; the sample goes by its lidar_path (relative to the
// dataroot, for a backend started on the same data), or inline when the scan has none.
std::unique_ptr<LiveSource> make_backend_source(BackendOptions options);

}  // namespace app
