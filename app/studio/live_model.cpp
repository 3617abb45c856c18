#include "app/studio/live_model.h"

#include <chrono>
#include <stdexcept>

#ifdef SL_STUDIO_HAVE_NET
#include "model/net/inference.h"
#endif

namespace app {

#ifdef SL_STUDIO_HAVE_NET
struct LiveModel::Impl {
  model::InferenceSession session;
};
#else
struct LiveModel::Impl {};
#endif

LiveModel::LiveModel() = default;
LiveModel::LiveModel(LiveModel&&) noexcept = default;
LiveModel& LiveModel::operator=(LiveModel&&) noexcept = default;
LiveModel::~LiveModel() = default;

bool LiveModel::built_with_network() {
#ifdef SL_STUDIO_HAVE_NET
  return true;
#else
  return false;
#endif
}

bool LiveModel::loaded() const { return impl_ != nullptr; }

void LiveModel::load(const std::string& checkpoint_path) {
#ifdef SL_STUDIO_HAVE_NET
  auto impl = std::make_unique<Impl>(Impl{model::InferenceSession::load(checkpoint_path)});
  impl_ = std::move(impl);
  path_ = checkpoint_path;
#else
  throw std::runtime_error(checkpoint_path + ": this studio was built without the network (sl_net); "
                           "rebuild with -DSL_WITH_TORCH=ON to run checkpoints live");
#endif
}

std::string LiveModel::description() const {
#ifdef SL_STUDIO_HAVE_NET
  if (impl_) return impl_->session.model_name() + " (" + model::variant_name(impl_->session.variant()) + ")";
#endif
  return "no checkpoint";
}

LiveAnswer LiveModel::answer(const model::Scene& scene, const std::string& question, const std::string& qa_id) {
#ifdef SL_STUDIO_HAVE_NET
  if (!impl_) throw std::runtime_error("no checkpoint is loaded");
  if (scene.points.empty()) throw std::runtime_error("sample " + scene.sample_token + ": the scan has no points loaded");
  using clock = std::chrono::steady_clock;
  LiveAnswer out;
  out.encoding_cached = impl_->session.has_scene() && impl_->session.encoded_sample_token() == scene.sample_token;
  auto t0 = clock::now();
  impl_->session.encode(scene);
  auto t1 = clock::now();
  try {
    const std::string asked = impl_->session.tokenizer().snap_coordinates(question, &out.snapped);
    out.trace = impl_->session.answer(asked, qa_id);
  } catch (const model::UnknownWordsError& e) {
    throw LiveError(e.what(), e.words());
  }
  auto t2 = clock::now();
  out.encode_ms = out.encoding_cached ? 0.0 : std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.answer_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return out;
#else
  (void)scene;
  (void)question;
  (void)qa_id;
  throw std::runtime_error("this studio was built without the network (sl_net)");
#endif
}

}  // namespace app
