// The annotation store over one QA file: per-record label status and corrections, undo / redo,
// and a journal beside the QA file (qa.jsonl.journal) that makes every change durable before
// the store reports it saved. The QA file itself is never written. Reopening replays the
// journal; the same code applies a change live and on replay, so both give the same state.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/studio/annotation/annotation_edit.h"
#include "app/studio/annotation/journal_entry.h"
#include "app/studio/annotation/journal_file.h"
#include "app/studio/annotation/record_checker.h"

namespace app {

struct ExportOptions {
  bool include_wrong = true;  // false: leave out records labelled "wrong"
};

class AnnotationStore {
 public:
  // Reads `qa_path` and opens its journal (journal_path_for(qa_path)): replays it when it
  // exists, creates it (header line, fsynced, directory fsynced) when not. Throws JournalError
  // when the journal belongs to another QA file, is damaged before its last line, or is in use;
  // std::runtime_error for an unreadable QA file.
  explicit AnnotationStore(const std::string& qa_path);
  // The same over a QA file already read (model::read_qa_file): its records are not parsed again.
  explicit AnnotationStore(const model::QaFile& file);

  // Beside the QA file's canonical path (links resolved), so that every name of one QA file
  // shares one journal and its lock.
  static std::string journal_path_for(const std::string& qa_path);

  const std::string& qa_path() const { return qa_path_; }
  const std::string& journal_path() const { return journal_.path(); }
  // Problems replay recovered from (a torn last line), one sentence each, for the status bar.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Journal entries replayed when the store opened (0 for a new journal).
  int64_t replayed() const { return replayed_; }

  size_t size() const { return states_.size(); }
  std::optional<size_t> find(const std::string& id) const;
  const model::QaRecord& record(size_t i) const { return states_.at(i).record; }
  const RecordLabel& label(size_t i) const { return states_.at(i).label; }
  const RecordState& state(size_t i) const { return states_.at(i); }
  const model::QaRecord& original(size_t i) const { return source_.at(i).record; }
  // The record differs from the QA file (label aside). Cached: cheap enough to call per table row.
  bool corrected(size_t i) const { return corrected_.at(i) != 0; }
  std::array<int, model::kNumLabelStatuses> status_counts() const;

  // Edits. Each is written to the journal and fsynced before it returns the entry's seq;
  // a change that changes nothing returns 0 and writes nothing. Throws std::invalid_argument
  // when the edit does not apply to the record (nothing written), std::runtime_error when the
  // journal cannot be written (nothing changed).
  int64_t set_label(size_t i, model::LabelStatus status, const std::string& note);
  int64_t correct_target(size_t i, const model::Box& box);
  int64_t change_class(size_t i, model::ObjectClass cls);
  int64_t flip_maneuver(size_t i);
  int64_t edit_question(size_t i, const std::string& question);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // Reverts the latest edit not yet undone (journaled as an "undo" entry); returns the record
  // index it touched, or nullopt when there is nothing to undo.
  std::optional<size_t> undo();
  std::optional<size_t> redo();
  // What undo() / redo() would do, e.g. "change_class s0/single_step/0"; "" when nothing.
  std::string undo_description() const;
  std::string redo_description() const;

  // seq of the last durable entry: everything up to it survives a crash.
  int64_t saved_seq() const { return last_seq_; }

  // The rules of docs/qa_rules.md the record i breaks on `scene` (its keyframe), as `checker` names them.
  std::vector<std::string> recheck(size_t i, const model::Scene& scene, const RecordChecker& checker) const;

  // Writes every record in its current state with "label_status" and "label_note" added, via a
  // temporary file, fsync and rename. Refuses the source QA file and the journal as targets.
  void export_qa(const std::string& out_path, const ExportOptions& options = {}) const;

 private:
  struct EditEntry {
    EditKind kind;
    size_t index;
    RecordState before, after;
  };

  int64_t commit(size_t i, EditKind kind, const RecordState& after);
  // Checks that `e` applies to the current state (throws JournalError naming `where` if not),
  // then applies it. Live changes and replay both go through here.
  void apply(const JournalEntry& e, const std::string& where);
  void append_and_apply(JournalEntry e);
  // Journals an undo or a redo of the edit on top of `stack` (undo_ or redo_); its record index.
  std::optional<size_t> journal_step(JournalOp op, const std::vector<int64_t>& stack);
  void set_state(size_t i, const RecordState& s);
  std::string describe(int64_t seq) const;

  std::string qa_path_;
  std::vector<RecordState> source_;  // as read from the QA file
  std::vector<RecordState> states_;  // current
  std::vector<char> corrected_;      // states_[i].record != source_[i].record
  std::unordered_map<std::string, size_t> by_id_;
  std::unordered_map<int64_t, EditEntry> edits_;  // seq -> edit
  std::vector<int64_t> undo_, redo_;              // seqs of edits
  int64_t last_seq_ = 0;
  int64_t replayed_ = 0;
  JournalFile journal_;
  std::vector<std::string> warnings_;
};

}  // namespace app
