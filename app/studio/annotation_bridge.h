// The studio's face of the annotation store (app/studio/annotation): label status with a note, target / class / maneuver / question corrections,
// undo and redo, each change journaled and durable before it is shown as saved, export.
// The panels call only this, so the store's own API can evolve behind one file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/analysis/label_status.h"
#include "model/qa_record.h"
#include "model/scene.h"

namespace app {

class AnnotationBridge {
 public:
  // Opens (or creates) the journal beside `qa_path` and replays it over `records`.
  // `restored` receives a line such as "restored 3 changes from qa.jsonl.journal".
  static std::unique_ptr<AnnotationBridge> open(const std::string& qa_path,
                                                const std::vector<model::QaRecord>& records, std::string* restored);
  virtual ~AnnotationBridge() = default;

  virtual bool journaled() const = 0;             // false: the store is not built; edits live in memory
  virtual std::string journal_path() const = 0;
  virtual int revision() const = 0;               // changes whenever any label or record changes

  // The record with every correction applied (index into the source records).
  virtual const model::QaRecord& record(int index) const = 0;
  virtual model::LabelStatus status(int index) const = 0;
  virtual std::string note(int index) const = 0;
  virtual bool edited(int index) const = 0;       // any correction beyond the label

  // Each returns false with `error` set when the change was refused (nothing journaled).
  virtual bool set_label(int index, model::LabelStatus status, const std::string& note, std::string* error) = 0;
  // The target becomes `box` (class, centre, token): a click on a box snaps to its centre.
  virtual bool set_target(int index, const model::Box& box, std::string* error) = 0;
  virtual bool set_class(int index, const std::string& cls, std::string* error) = 0;
  virtual bool flip_maneuver(int index, std::string* error) = 0;
  virtual bool set_question(int index, const std::string& question, std::string* error) = 0;

  virtual bool can_undo() const = 0;
  virtual bool can_redo() const = 0;
  // Returns the record index the undone / redone change touched, -1 when nothing to do.
  virtual int undo() = 0;
  virtual int redo() = 0;

  // Writes the corrected QA file (records with their label status); throws naming the path.
  virtual void export_qa(const std::string& path) const = 0;
  // The docs/qa_rules.md rules the (corrected) record breaks on `scene`; empty when it passes.
  virtual std::vector<std::string> check_rules(int index, const model::Scene& scene) const = 0;
};

}  // namespace app
