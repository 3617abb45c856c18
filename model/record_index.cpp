#include "model/record_index.h"

#include <cmath>

#include "model/trace.h"

namespace model {

const Box* find_box(const Scene& scene, const std::string& token) {
  if (token.empty()) return nullptr;
  for (const Box& b : scene.boxes)
    if (b.token == token) return &b;
  return nullptr;
}

const Box* find_box(const Scene& scene, const QaObject& obj) {
  if (const Box* b = find_box(scene, obj.annotation_token)) return b;
  for (const Box& b : scene.boxes)
    if (std::hypot(b.x - obj.xy[0], b.y - obj.xy[1]) < 1e-3) return &b;
  return nullptr;
}

RecordIndex::RecordIndex(const std::vector<Scene>* scenes, const std::vector<QaRecord>* records,
                         const std::vector<Trace>* traces)
    : scenes_(scenes), records_(records), traces_(traces) {
  // A position is stored only for a vector that is there, so a lookup never follows a null.
  if (scenes) {
    scene_at_.reserve(scenes->size());
    for (size_t i = 0; i < scenes->size(); ++i) scene_at_.try_emplace((*scenes)[i].sample_token, i);
  }
  if (records) {
    record_at_.reserve(records->size());
    for (size_t i = 0; i < records->size(); ++i) record_at_.try_emplace((*records)[i].id, i);
  }
  if (traces) {
    trace_at_.reserve(traces->size());
    for (size_t i = 0; i < traces->size(); ++i) trace_at_.try_emplace((*traces)[i].qa_id, i);
  }
}

std::optional<size_t> RecordIndex::find(const Positions& m, const std::string& key) {
  auto it = m.find(key);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

const Scene* RecordIndex::scene(const std::string& sample_token) const {
  auto i = scene_index(sample_token);
  return i ? &(*scenes_)[*i] : nullptr;
}

const QaRecord* RecordIndex::record(const std::string& qa_id) const {
  auto i = record_index(qa_id);
  return i ? &(*records_)[*i] : nullptr;
}

const Trace* RecordIndex::trace(const std::string& qa_id) const {
  auto i = trace_index(qa_id);
  return i ? &(*traces_)[*i] : nullptr;
}

const Box* RecordIndex::target_box(const QaRecord& r) const {
  const Scene* s = scene_of(r);
  return s && r.target ? find_box(*s, *r.target) : nullptr;
}

}  // namespace model
