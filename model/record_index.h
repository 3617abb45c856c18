// One lookup from a QA record to its keyframe, its trace and its boxes, built once over what a
// command loaded: the keyframes of a dataset, the QA records and, where there are any, the
// traces. Every reader of records (the CLI, the studio, the trainer, the evaluator, the trace
// checks) asks it instead of building its own maps; compare the nuScenes devkit's
// get(table, token).
//
// The index holds positions, not copies: it refers to the vectors it was built over, which
// must outlive it and keep their order; a null vector is an empty one. A token or id given twice resolves to its first entry
// (the loaders and read_qa_file already refuse repeats; a traces file may hold them).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"

namespace model {

struct Trace;

// The annotated box a QA object names: by annotation token, else (KITTI records, hand-written
// records without tokens) the box whose centre is the object's centre within 1 mm. nullptr
// when the scene holds neither.
const Box* find_box(const Scene& scene, const QaObject& obj);
// The box with this annotation token, or nullptr.
const Box* find_box(const Scene& scene, const std::string& token);

class RecordIndex {
 public:
  RecordIndex() = default;
  RecordIndex(const std::vector<Scene>* scenes, const std::vector<QaRecord>* records,
              const std::vector<Trace>* traces = nullptr);

  // Positions in the vectors the index was built over; nullopt when absent.
  std::optional<size_t> scene_index(const std::string& sample_token) const { return find(scene_at_, sample_token); }
  std::optional<size_t> record_index(const std::string& qa_id) const { return find(record_at_, qa_id); }
  std::optional<size_t> trace_index(const std::string& qa_id) const { return find(trace_at_, qa_id); }

  const Scene* scene(const std::string& sample_token) const;
  const QaRecord* record(const std::string& qa_id) const;
  const Trace* trace(const std::string& qa_id) const;
  const Scene* scene_of(const QaRecord& r) const { return scene(r.sample_token); }
  // The target's box in the record's keyframe (find_box), or nullptr.
  const Box* target_box(const QaRecord& r) const;

 private:
  using Positions = std::unordered_map<std::string, size_t>;
  static std::optional<size_t> find(const Positions& m, const std::string& key);

  const std::vector<Scene>* scenes_ = nullptr;
  const std::vector<QaRecord>* records_ = nullptr;
  const std::vector<Trace>* traces_ = nullptr;
  Positions scene_at_, record_at_, trace_at_;
};

}  // namespace model
