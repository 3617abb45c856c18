// The lines of the annotation journal as data (docs/annotation.md): a header naming the source
// QA file and its SHA-256, then one entry per change: an edit (kind, record id, the record's
// state before and after), an undo or a redo (the seq of the edit they revert or re-apply).
#pragma once

#include <cstdint>
#include <string>

#include "app/studio/annotation/annotation_edit.h"

namespace app {

constexpr const char* kJournalFormat = "spatiallidar-annotation-journal";
constexpr int kJournalVersion = 1;

struct JournalHeader {
  std::string source_name;    // file name of the QA file (no directory: the pair may move together)
  std::string source_sha256;  // of the QA file's bytes
  uint64_t source_bytes = 0;
  uint64_t records = 0;
};

enum class JournalOp { header, edit, undo, redo };

struct JournalEntry {
  int64_t seq = 0;  // 0 for the header, then 1, 2, 3 ... one per line
  JournalOp op = JournalOp::edit;
  JournalHeader header;        // op == header
  EditKind kind = EditKind::set_label;  // op == edit
  std::string record_id;       // op == edit
  RecordState before, after;   // op == edit
  int64_t of = 0;              // op == undo | redo: seq of the edit
};

// One JSON object on one line (no crc; JournalFile adds it).
std::string entry_to_payload(const JournalEntry& e);
// Throws JournalError naming `where` ("qa.jsonl.journal:7") and the field.
JournalEntry entry_from_payload(const std::string& payload, const std::string& where);

// A record's label fields read from (and removed from) record.extra_json: "label_status" and
// "label_note", as an exported file carries them. Throws std::runtime_error naming `where`.
RecordLabel take_label_fields(model::QaRecord& record, const std::string& where);
// record with "label_status" / "label_note" set in its extra fields (the export form).
// `original` (may be null): the record as the source file had it; the values of the fields
// that differ from it are kept in "label_original".
model::QaRecord with_label_fields(const model::QaRecord& record, const RecordLabel& label,
                                  const model::QaRecord* original = nullptr);

}  // namespace app
