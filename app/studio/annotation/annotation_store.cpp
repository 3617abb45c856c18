#include "app/studio/annotation/annotation_store.h"

#include <filesystem>
#include <stdexcept>

#include "app/studio/annotation/checksums.h"

namespace app {

namespace fs = std::filesystem;

namespace {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

std::string AnnotationStore::journal_path_for(const std::string& qa_path) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(qa_path, ec);
  return (ec ? qa_path : real.string()) + ".journal";
}

AnnotationStore::AnnotationStore(const std::string& qa_path) : AnnotationStore(model::read_qa_file(qa_path)) {}

AnnotationStore::AnnotationStore(const model::QaFile& file) : qa_path_(file.path) {
  // The records and the hash come from the same bytes, so the journal is tied to what we parsed
  // (read_qa_file has refused a repeated id: the journal addresses records by id).
  const std::string& qa_path = file.path;
  const std::string& bytes = file.bytes;
  source_.reserve(file.records.size());
  for (size_t i = 0; i < file.records.size(); ++i) {
    const std::string where = qa_path + ":" + std::to_string(file.lines.at(i));
    RecordState s;
    s.record = file.records[i];
    s.label = take_label_fields(s.record, where);
    by_id_.emplace(s.record.id, source_.size());
    source_.push_back(std::move(s));
  }
  states_ = source_;
  corrected_.assign(source_.size(), 0);

  JournalHeader header;
  header.source_name = fs::path(qa_path).filename().string();
  header.source_sha256 = sha256_hex(bytes);
  header.source_bytes = bytes.size();
  header.records = source_.size();

  const std::string jpath = journal_path_for(qa_path);
  if (!fs::exists(jpath)) {
    JournalEntry h;
    h.op = JournalOp::header;
    h.header = header;
    journal_ = JournalFile::create(jpath, entry_to_payload(h));
    return;
  }

  std::vector<std::string> payloads;
  journal_ = JournalFile::open(jpath, payloads, warnings_);
  if (payloads.empty())
    throw JournalError(jpath + ": no intact header line; this is not an annotation journal of " + qa_path +
                       " (move it aside to start a new one)");
  JournalEntry h = entry_from_payload(payloads[0], jpath + ":1");
  if (h.op != JournalOp::header || h.seq != 0) throw JournalError(jpath + ":1: expected the header line (seq 0, op header)");
  if (h.header.source_sha256 != header.source_sha256)
    throw JournalError(jpath + ": this journal belongs to a different QA file: it was made for '" + h.header.source_name +
                       "' with SHA-256 " + h.header.source_sha256 + " (" + std::to_string(h.header.source_bytes) +
                       " bytes), but " + qa_path + " has SHA-256 " + header.source_sha256 + " (" +
                       std::to_string(header.source_bytes) +
                       " bytes). Open the QA file it was made for, or move the journal aside to start over.");
  for (size_t k = 1; k < payloads.size(); ++k) {
    std::string where = jpath + ":" + std::to_string(k + 1);
    JournalEntry e = entry_from_payload(payloads[k], where);
    if (e.seq != last_seq_ + 1)
      throw JournalError(where + ": journal field 'seq': expected " + std::to_string(last_seq_ + 1) + ", got " +
                         std::to_string(e.seq));
    apply(e, where);
    last_seq_ = e.seq;
  }
  replayed_ = last_seq_;
  journal_.cut_torn_tail();  // only now that the journal is known to be ours and consistent
}

std::optional<size_t> AnnotationStore::find(const std::string& id) const {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) return std::nullopt;
  return it->second;
}

void AnnotationStore::set_state(size_t i, const RecordState& s) {
  states_[i] = s;
  corrected_[i] = model::to_json_line(s.record) != model::to_json_line(source_[i].record);
}

std::array<int, model::kNumLabelStatuses> AnnotationStore::status_counts() const {
  std::array<int, model::kNumLabelStatuses> c{};
  for (const RecordState& s : states_) ++c[static_cast<int>(s.label.status)];
  return c;
}

void AnnotationStore::apply(const JournalEntry& e, const std::string& where) {
  switch (e.op) {
    case JournalOp::header: throw JournalError(where + ": a second header line");
    case JournalOp::edit: {
      auto idx = find(e.record_id);
      if (!idx) throw JournalError(where + ": journal field 'id': no record '" + e.record_id + "' in " + qa_path_);
      if (!same_state(states_[*idx], e.before))
        throw JournalError(where + ": the edit of " + e.record_id +
                           " starts from a state the record is not in; the journal does not match its QA file");
      set_state(*idx, e.after);
      edits_[e.seq] = EditEntry{e.kind, *idx, e.before, e.after};
      undo_.push_back(e.seq);
      redo_.clear();
      return;
    }
    case JournalOp::undo:
    case JournalOp::redo: {
      bool is_undo = e.op == JournalOp::undo;
      std::vector<int64_t>& from = is_undo ? undo_ : redo_;
      std::vector<int64_t>& to = is_undo ? redo_ : undo_;
      if (from.empty() || from.back() != e.of)
        throw JournalError(where + ": journal field 'of': expected " +
                           (from.empty() ? std::string("nothing (no edit to ") + (is_undo ? "undo" : "redo") + ")"
                                         : std::to_string(from.back())) +
                           ", got " + std::to_string(e.of));
      const EditEntry& ed = edits_.at(e.of);
      const RecordState& expect = is_undo ? ed.after : ed.before;
      if (!same_state(states_[ed.index], expect))
        throw JournalError(where + ": the " + (is_undo ? "undo" : "redo") + " of seq " + std::to_string(e.of) +
                           " finds record " + states_[ed.index].record.id + " in another state");
      set_state(ed.index, is_undo ? ed.before : ed.after);
      from.pop_back();
      to.push_back(e.of);
      return;
    }
  }
}

void AnnotationStore::append_and_apply(JournalEntry e) {
  e.seq = last_seq_ + 1;
  const std::string where = journal_.path() + " (seq " + std::to_string(e.seq) + ")";
  // The journal must only receive entries that fit the current state: undo/redo are built from
  // the stacks, an edit from the current state; check the edit before it becomes durable.
  if (e.op == JournalOp::edit) {
    auto idx = find(e.record_id);
    if (!idx || !same_state(states_[*idx], e.before)) throw std::logic_error(where + ": edit built from a stale state");
  }
  journal_.append(entry_to_payload(e));  // durable from here
  last_seq_ = e.seq;
  apply(e, where);
}

int64_t AnnotationStore::commit(size_t i, EditKind kind, const RecordState& after) {
  const RecordState& before = states_.at(i);
  if (same_state(before, after)) return 0;
  JournalEntry e;
  e.op = JournalOp::edit;
  e.kind = kind;
  e.record_id = before.record.id;
  e.before = before;
  e.after = after;
  append_and_apply(std::move(e));
  return last_seq_;
}

int64_t AnnotationStore::set_label(size_t i, model::LabelStatus status, const std::string& note) {
  return commit(i, EditKind::set_label, with_label(states_.at(i), status, note));
}

int64_t AnnotationStore::correct_target(size_t i, const model::Box& box) {
  return commit(i, EditKind::correct_target, with_target_box(states_.at(i), box));
}

int64_t AnnotationStore::change_class(size_t i, model::ObjectClass cls) {
  return commit(i, EditKind::change_class, with_class(states_.at(i), cls));
}

int64_t AnnotationStore::flip_maneuver(size_t i) {
  return commit(i, EditKind::flip_maneuver, with_maneuver_flipped(states_.at(i)));
}

int64_t AnnotationStore::edit_question(size_t i, const std::string& question) {
  return commit(i, EditKind::edit_question, with_question(states_.at(i), question));
}

std::optional<size_t> AnnotationStore::undo() { return journal_step(JournalOp::undo, undo_); }
std::optional<size_t> AnnotationStore::redo() { return journal_step(JournalOp::redo, redo_); }

std::optional<size_t> AnnotationStore::journal_step(JournalOp op, const std::vector<int64_t>& stack) {
  if (stack.empty()) return std::nullopt;
  JournalEntry e;
  e.op = op;
  e.of = stack.back();
  const size_t index = edits_.at(e.of).index;
  append_and_apply(std::move(e));  // moves the seq from one stack to the other
  return index;
}

std::string AnnotationStore::describe(int64_t seq) const {
  const EditEntry& ed = edits_.at(seq);
  return std::string(edit_kind_name(ed.kind)) + " " + states_[ed.index].record.id;
}

std::string AnnotationStore::undo_description() const { return undo_.empty() ? "" : describe(undo_.back()); }
std::string AnnotationStore::redo_description() const { return redo_.empty() ? "" : describe(redo_.back()); }

std::vector<std::string> AnnotationStore::recheck(size_t i, const model::Scene& scene,
                                                  const RecordChecker& checker) const {
  const model::QaRecord& r = states_.at(i).record;
  if (r.sample_token != scene.sample_token)
    throw std::invalid_argument("record " + r.id + ": re-check needs its keyframe " + r.sample_token + ", got scene " +
                                scene.sample_token);
  return checker(scene, r);
}

void AnnotationStore::export_qa(const std::string& out_path, const ExportOptions& options) const {
  if (same_file(out_path, qa_path_))
    throw std::invalid_argument(out_path + ": export would overwrite the source QA file, which is never modified");
  if (same_file(out_path, journal_.path()))
    throw std::invalid_argument(out_path + ": export would overwrite the annotation journal");
  std::string content;
  for (size_t i = 0; i < states_.size(); ++i) {
    const RecordState& s = states_[i];
    if (!options.include_wrong && s.label.status == model::LabelStatus::wrong) continue;
    RecordLabel label = s.label;
    label.status = model::exported_status(s.label.status, corrected(i));
    content += model::to_json_line(with_label_fields(s.record, label, corrected(i) ? &source_[i].record : nullptr));
    content += '\n';
  }
  write_file_durably(out_path, content);
}

}  // namespace app
