// The studio's face of the annotation store (app/studio/annotation): label status with a note,
// target / class / maneuver / question corrections, undo and redo, each change journaled and
// durable before it is shown as saved, export. The panels call only this, so the store's own
// API can evolve behind one file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/analysis/label_status.h"
#include "model/qa_record.h"
#include "model/scene.h"

namespace app {

class AnnotationStore;

class AnnotationBridge {
 public:
  // Opens (or creates) the journal beside `qa_path` and replays it over the file's records.
  // `restored` receives a line such as "restored 3 journaled changes from qa.jsonl.journal".
  // Throws std::runtime_error naming the file (a journal another studio holds, a damaged one).
  static std::unique_ptr<AnnotationBridge> open(const std::string& qa_path, std::string* restored);
  // The same over a QA file already read (the studio's records come from the same read).
  static std::unique_ptr<AnnotationBridge> open(const model::QaFile& file, std::string* restored);
  ~AnnotationBridge();

  std::string journal_path() const;
  int revision() const { return revision_; }  // changes whenever any label or record changes

  // The record with every correction applied (index into the source records).
  const model::QaRecord& record(int index) const;
  model::LabelStatus status(int index) const;
  std::string note(int index) const;
  bool edited(int index) const;  // any correction beyond the label

  // Each returns false with `error` set when the change was refused (nothing journaled).
  bool set_label(int index, model::LabelStatus status, const std::string& note, std::string* error);
  // The target becomes `box` (class, centre, token): a click on a box snaps to its centre.
  bool set_target(int index, const model::Box& box, std::string* error);
  bool set_class(int index, const std::string& cls, std::string* error);
  bool flip_maneuver(int index, std::string* error);
  bool set_question(int index, const std::string& question, std::string* error);

  bool can_undo() const;
  bool can_redo() const;
  // Returns the record index the undone / redone change touched, -1 when nothing to do.
  int undo();
  int redo();

  // Writes the corrected QA file (records with their label status); throws naming the path.
  void export_qa(const std::string& path) const;
  // The docs/qa_rules.md rules the (corrected) record breaks on `scene`; empty when it passes.
  std::vector<std::string> check_rules(int index, const model::Scene& scene) const;

 private:
  explicit AnnotationBridge(std::unique_ptr<AnnotationStore> store);
  template <class F>
  bool run(std::string* error, F&& change);
  int moved(std::optional<size_t> index);
  std::unique_ptr<AnnotationStore> store_;
  int revision_ = 0;
};

}  // namespace app
