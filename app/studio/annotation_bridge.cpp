// AnnotationBridge over the annotation store: every edit is journaled and fsynced by
// AnnotationStore before it returns.
#include "app/studio/annotation_bridge.h"

#include <stdexcept>

#include "app/studio/annotation/annotation_store.h"
#include "app/studio/annotation/record_checker.h"

namespace app {

std::unique_ptr<AnnotationBridge> AnnotationBridge::open(const std::string& qa_path, std::string* restored) {
  return open(model::read_qa_file(qa_path), restored);
}

std::unique_ptr<AnnotationBridge> AnnotationBridge::open(const model::QaFile& file, std::string* restored) {
  std::unique_ptr<AnnotationBridge> bridge(new AnnotationBridge(std::make_unique<AnnotationStore>(file)));
  if (restored) {
    const AnnotationStore& st = *bridge->store_;
    *restored = st.replayed() > 0 ? "restored " + std::to_string(st.replayed()) + " journaled changes from " +
                                        st.journal_path()
                                  : "journal " + st.journal_path();
    for (const auto& w : st.warnings()) *restored += "; " + w;
  }
  return bridge;
}

AnnotationBridge::AnnotationBridge(std::unique_ptr<AnnotationStore> store) : store_(std::move(store)) {}
AnnotationBridge::~AnnotationBridge() = default;

std::string AnnotationBridge::journal_path() const { return store_->journal_path(); }
const model::QaRecord& AnnotationBridge::record(int i) const { return store_->record(static_cast<size_t>(i)); }
model::LabelStatus AnnotationBridge::status(int i) const { return store_->label(static_cast<size_t>(i)).status; }
std::string AnnotationBridge::note(int i) const { return store_->label(static_cast<size_t>(i)).note; }
bool AnnotationBridge::edited(int i) const { return store_->corrected(static_cast<size_t>(i)); }

template <class F>
bool AnnotationBridge::run(std::string* err, F&& change) {
  try {
    if (change() == 0) {
      if (err) *err = "nothing changed";
      return false;
    }
    ++revision_;
    return true;
  } catch (const std::exception& e) {
    if (err) *err = e.what();
    return false;
  }
}

int AnnotationBridge::moved(std::optional<size_t> i) {
  if (!i) return -1;
  ++revision_;
  return static_cast<int>(*i);
}

bool AnnotationBridge::set_label(int i, model::LabelStatus st, const std::string& note, std::string* err) {
  return run(err, [&] { return store_->set_label(static_cast<size_t>(i), st, note); });
}
bool AnnotationBridge::set_target(int i, const model::Box& b, std::string* err) {
  return run(err, [&] { return store_->correct_target(static_cast<size_t>(i), b); });
}
bool AnnotationBridge::set_class(int i, const std::string& cls, std::string* err) {
  const auto c = model::class_from_name(cls);
  if (!c) {
    if (err) *err = "unknown class '" + cls + "'";
    return false;
  }
  return run(err, [&] { return store_->change_class(static_cast<size_t>(i), *c); });
}
bool AnnotationBridge::flip_maneuver(int i, std::string* err) {
  return run(err, [&] { return store_->flip_maneuver(static_cast<size_t>(i)); });
}
bool AnnotationBridge::set_question(int i, const std::string& q, std::string* err) {
  return run(err, [&] { return store_->edit_question(static_cast<size_t>(i), q); });
}
bool AnnotationBridge::can_undo() const { return store_->can_undo(); }
bool AnnotationBridge::can_redo() const { return store_->can_redo(); }
int AnnotationBridge::undo() { return moved(store_->undo()); }
int AnnotationBridge::redo() { return moved(store_->redo()); }
void AnnotationBridge::export_qa(const std::string& path) const { store_->export_qa(path); }
std::vector<std::string> AnnotationBridge::check_rules(int i, const model::Scene& scene) const {
  return store_->recheck(static_cast<size_t>(i), scene, spec_qa_checker());
}

}  // namespace app
