// The two live sources: the checkpoint in this process and a backend child process. Both time
// the scan's encoding (skipped when the scan was the last one encoded) and the answer.
#include "app/studio/live_source.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

class CheckpointSource : public LiveSource {
 public:
  explicit CheckpointSource(LiveModel model) : model_(std::move(model)) {}
  std::string description() const override { return model_.description(); }
  LiveAnswer answer(const model::Scene& scene, const std::string& question, const std::string& qa_id) override {
    return model_.answer(scene, question, qa_id);
  }

 private:
  LiveModel model_;
};

class BackendSource : public LiveSource {
 public:
  explicit BackendSource(BackendOptions options) : client_(std::move(options)) {}

  void start() override {
    encoded_.clear();
    client_.start();
  }
  void restart() override { start(); }
  bool restartable() const override { return true; }
  void interrupt() override { client_.interrupt(); }
  void clear_interrupt() override { client_.clear_interrupt(); }

  std::string description() const override {
    if (client_.name().empty()) return client_.label();
    return client_.name() + (client_.variant().empty() ? "" : " (" + client_.variant() + ")") + ", " + client_.label();
  }

  LiveAnswer answer(const model::Scene& scene, const std::string& question, const std::string& qa_id) override {
    if (scene.points.empty() && scene.lidar_path.empty())
      throw std::runtime_error("sample " + scene.sample_token + ": the scan has no points loaded");
    model::BackendSample sample;
    sample.token = scene.sample_token;
    sample.lidar_path = scene.lidar_path;
    if (sample.lidar_path.empty()) {
      sample.points = scene.points;
      sample.inline_points = true;
    }
    LiveAnswer out;
    out.encoding_cached = client_.running() && encoded_ == scene.sample_token;
    try {
      auto t0 = Clock::now();
      if (!out.encoding_cached) {
        encoded_.clear();
        client_.encode(sample);
        encoded_ = scene.sample_token;
        out.encode_ms = ms_since(t0);
      }
      t0 = Clock::now();
      out.trace = client_.answer(sample, question, qa_id);
      out.answer_ms = ms_since(t0);
    } catch (...) {
      if (!client_.running()) encoded_.clear();
      throw;
    }
    return out;
  }

 private:
  BackendClient client_;
  std::string encoded_;  // token of the scan the running backend encoded last
};

}  // namespace

std::unique_ptr<LiveSource> make_checkpoint_source(LiveModel model) {
  return std::make_unique<CheckpointSource>(std::move(model));
}

std::unique_ptr<LiveSource> make_backend_source(BackendOptions options) {
  return std::make_unique<BackendSource>(std::move(options));
}

}  // namespace app
