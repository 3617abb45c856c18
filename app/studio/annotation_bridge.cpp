// AnnotationBridge over the annotation store when it is built (app/studio/annotation);
// otherwise an in-memory store with the same undo / redo behaviour, so the UI still works
// and says plainly that nothing is journaled.
#include "app/studio/annotation_bridge.h"

#include <stdexcept>

#ifdef SL_STUDIO_HAVE_ANNOTATION
#include "app/studio/annotation/annotation_store.h"
#endif

namespace app {

namespace {

#ifndef SL_STUDIO_HAVE_ANNOTATION
struct Entry {
  model::QaRecord record;
  model::LabelStatus status = model::LabelStatus::unreviewed;
  std::string note;
  bool edited = false;
};

class MemoryBridge : public AnnotationBridge {
 public:
  MemoryBridge(const std::vector<model::QaRecord>& records) {
    for (const auto& r : records) entries_.push_back({r, model::LabelStatus::unreviewed, "", false});
  }
  bool journaled() const override { return false; }
  std::string journal_path() const override { return ""; }
  int revision() const override { return revision_; }
  const model::QaRecord& record(int i) const override { return entries_.at(i).record; }
  model::LabelStatus status(int i) const override { return entries_.at(i).status; }
  std::string note(int i) const override { return entries_.at(i).note; }
  bool edited(int i) const override { return entries_.at(i).edited; }

  bool set_label(int i, model::LabelStatus st, const std::string& note, std::string*) override {
    Entry e = entries_.at(i);
    e.status = st;
    e.note = note;
    return apply(i, e);
  }
  bool set_target(int i, const model::Box& b, std::string* err) override {
    Entry e = entries_.at(i);
    if (!e.record.target) return fail(err, "the record has no target");
    e.record.target = model::QaObject{std::string(model::class_name(b.cls)), {b.x, b.y}, b.token};
    e.edited = true;
    return apply(i, e);
  }
  bool set_class(int i, const std::string& cls, std::string* err) override {
    Entry e = entries_.at(i);
    if (!e.record.target) return fail(err, "the record has no target");
    e.record.target->cls = cls;
    e.edited = true;
    return apply(i, e);
  }
  bool flip_maneuver(int i, std::string* err) override {
    Entry e = entries_.at(i);
    if (!e.record.feasible) return fail(err, "not a maneuver record");
    e.record.feasible = !*e.record.feasible;
    e.record.answer = *e.record.feasible ? "yes" : "no";
    e.edited = true;
    return apply(i, e);
  }
  bool set_question(int i, const std::string& q, std::string* err) override {
    if (q.empty()) return fail(err, "the question is empty");
    Entry e = entries_.at(i);
    e.record.question = q;
    e.edited = true;
    return apply(i, e);
  }
  bool can_undo() const override { return !undo_.empty(); }
  bool can_redo() const override { return !redo_.empty(); }
  int undo() override { return swap(undo_, redo_); }
  int redo() override { return swap(redo_, undo_); }
  void export_qa(const std::string& path) const override {
    std::vector<model::QaRecord> out;
    for (const auto& e : entries_) out.push_back(e.record);
    model::write_qa_jsonl(path, out);
  }
  std::vector<std::string> check_rules(int, const model::Scene&) const override {
    return {"rule check needs the annotation store (not built)"};
  }

 private:
  bool fail(std::string* err, const char* why) {
    if (err) *err = why;
    return false;
  }
  bool apply(int i, const Entry& e) {
    undo_.push_back({i, entries_[i]});
    redo_.clear();
    entries_[i] = e;
    ++revision_;
    return true;
  }
  int swap(std::vector<std::pair<int, Entry>>& from, std::vector<std::pair<int, Entry>>& to) {
    if (from.empty()) return -1;
    auto [i, e] = from.back();
    from.pop_back();
    to.push_back({i, entries_[i]});
    entries_[i] = e;
    ++revision_;
    return i;
  }
  std::vector<Entry> entries_;
  std::vector<std::pair<int, Entry>> undo_, redo_;
  int revision_ = 0;
};


#endif

#ifdef SL_STUDIO_HAVE_ANNOTATION
// Every edit is journaled and fsynced by AnnotationStore before it returns.
class StoreBridge : public AnnotationBridge {
 public:
  explicit StoreBridge(const std::string& qa_path) : store_(qa_path) {}
  const AnnotationStore& store() const { return store_; }
  bool journaled() const override { return true; }
  std::string journal_path() const override { return store_.journal_path(); }
  int revision() const override { return revision_; }
  const model::QaRecord& record(int i) const override { return store_.record(static_cast<size_t>(i)); }
  model::LabelStatus status(int i) const override { return store_.label(static_cast<size_t>(i)).status; }
  std::string note(int i) const override { return store_.label(static_cast<size_t>(i)).note; }
  bool edited(int i) const override { return store_.corrected(static_cast<size_t>(i)); }

  bool set_label(int i, model::LabelStatus st, const std::string& note, std::string* err) override {
    return run(err, [&] { return store_.set_label(static_cast<size_t>(i), st, note); });
  }
  bool set_target(int i, const model::Box& b, std::string* err) override {
    return run(err, [&] { return store_.correct_target(static_cast<size_t>(i), b); });
  }
  bool set_class(int i, const std::string& cls, std::string* err) override {
    const auto c = model::class_from_name(cls);
    if (!c) {
      if (err) *err = "unknown class '" + cls + "'";
      return false;
    }
    return run(err, [&] { return store_.change_class(static_cast<size_t>(i), *c); });
  }
  bool flip_maneuver(int i, std::string* err) override {
    return run(err, [&] { return store_.flip_maneuver(static_cast<size_t>(i)); });
  }
  bool set_question(int i, const std::string& q, std::string* err) override {
    return run(err, [&] { return store_.edit_question(static_cast<size_t>(i), q); });
  }
  bool can_undo() const override { return store_.can_undo(); }
  bool can_redo() const override { return store_.can_redo(); }
  int undo() override { return moved(store_.undo()); }
  int redo() override { return moved(store_.redo()); }
  void export_qa(const std::string& path) const override { store_.export_qa(path); }
  std::vector<std::string> check_rules(int i, const model::Scene& scene) const override {
#ifdef SL_HAVE_QA_CHECK
    return store_.recheck(static_cast<size_t>(i), scene, spec_qa_checker());
#else
    (void)i;
    (void)scene;
    return {"docs/qa_rules.md re-check not built (model/qa check missing)"};
#endif
  }

 private:
  template <class F>
  bool run(std::string* err, F&& f) {
    try {
      if (f() == 0) {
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
  int moved(std::optional<size_t> i) {
    if (!i) return -1;
    ++revision_;
    return static_cast<int>(*i);
  }
  AnnotationStore store_;
  int revision_ = 0;
};
#endif

}  // namespace

std::unique_ptr<AnnotationBridge> AnnotationBridge::open(const std::string& qa_path,
                                                         const std::vector<model::QaRecord>& records,
                                                         std::string* restored) {
#ifdef SL_STUDIO_HAVE_ANNOTATION
  (void)records;
  auto bridge = std::make_unique<StoreBridge>(qa_path);
  if (restored) {
    *restored = bridge->store().replayed() > 0 ? "restored " + std::to_string(bridge->store().replayed()) +
                                                     " journaled changes from " + bridge->journal_path()
                                               : "journal " + bridge->journal_path();
    for (const auto& w : bridge->store().warnings()) *restored += "; " + w;
  }
  return bridge;
#else
  (void)qa_path;
  if (restored) *restored = "annotation store not built: labels are kept in memory only";
  return std::make_unique<MemoryBridge>(records);
#endif
}

}  // namespace app
