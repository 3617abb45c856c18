// The checkpoint the studio runs live, behind a small torch-free face: loading, the scan's
// encoding (cached by sample token inside the session) and one answer with its wall time.
// Built without the network (no sl_net target), every call reports that instead.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/scene.h"
#include "model/trace.h"

namespace app {

struct LiveAnswer {
  model::Trace trace;
  double encode_ms = 0;   // 0 when the scan's encoding came from the cache
  double answer_ms = 0;
  bool encoding_cached = false;
  // Coordinates of the question that were off the model's 0.25 m grid and were snapped to it
  // before asking ("-7.11 -> -7.00").
  std::vector<std::string> snapped;
};

class LiveModel {
 public:
  LiveModel();
  LiveModel(LiveModel&&) noexcept;
  LiveModel& operator=(LiveModel&&) noexcept;
  ~LiveModel();

  static bool built_with_network();

  // Throws std::runtime_error naming the file and what is wrong.
  void load(const std::string& checkpoint_path);
  bool loaded() const;
  const std::string& path() const { return path_; }
  std::string description() const;  // "spatiallidar_lm.ckpt (prl_keype)"

  // Throws UnknownWordsError-derived std::runtime_error whose `unknown` list names the words,
  // std::runtime_error for anything else. `scene` must hold its points.
  LiveAnswer answer(const model::Scene& scene, const std::string& question, const std::string& qa_id);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

// What went wrong in answer(): the words outside the vocabulary, if that was the cause.
struct LiveError : std::runtime_error {
  std::vector<std::string> unknown_words;
  LiveError(const std::string& what, std::vector<std::string> unknown)
      : std::runtime_error(what), unknown_words(std::move(unknown)) {}
};

}  // namespace app
