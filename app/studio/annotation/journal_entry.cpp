#include "app/studio/annotation/journal_entry.h"

#include <nlohmann/json.hpp>

#include "app/studio/annotation/journal_file.h"

namespace app {

using ordered = nlohmann::ordered_json;

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& field, const std::string& expected) {
  throw JournalError(where + ": journal field '" + field + "': expected " + expected);
}

const ordered& need(const ordered& j, const char* field, const std::string& where) {
  auto it = j.find(field);
  if (it == j.end()) bad(where, field, "present");
  return *it;
}

std::string need_string(const ordered& j, const char* field, const std::string& where) {
  const ordered& v = need(j, field, where);
  if (!v.is_string()) bad(where, field, "a string");
  return v.get<std::string>();
}

int64_t need_int(const ordered& j, const char* field, const std::string& where) {
  const ordered& v = need(j, field, where);
  if (!v.is_number_integer()) bad(where, field, "an integer");
  return v.get<int64_t>();
}

ordered state_json(const RecordState& s) {
  return ordered{{"record", ordered::parse(model::to_json_line(s.record))},
                 {"label_status", model::label_status_name(s.label.status)},
                 {"label_note", s.label.note}};
}

RecordState state_from_json(const ordered& j, const std::string& field, const std::string& where) {
  if (!j.is_object()) bad(where, field, "an object");
  RecordState s;
  auto rec = j.find("record");
  if (rec == j.end() || !rec->is_object()) bad(where, field + ".record", "a QA record object");
  try {
    s.record = model::qa_from_json_line(rec->dump(), where + " " + field + ".record");
  } catch (const std::runtime_error& e) {
    throw JournalError(e.what());
  }
  std::string status = need_string(j, "label_status", where);
  auto st = model::label_status_from_name(status);
  if (!st) bad(where, field + ".label_status", "unreviewed, verified, wrong, ambiguous or corrected (got '" + status + "')");
  s.label.status = *st;
  s.label.note = need_string(j, "label_note", where);
  return s;
}

const char* op_name(JournalOp op) {
  switch (op) {
    case JournalOp::header: return "header";
    case JournalOp::edit: return "edit";
    case JournalOp::undo: return "undo";
    case JournalOp::redo: return "redo";
  }
  return "?";
}

}  // namespace

std::string entry_to_payload(const JournalEntry& e) {
  ordered j;
  j["seq"] = e.seq;
  j["op"] = op_name(e.op);
  switch (e.op) {
    case JournalOp::header:
      j["format"] = kJournalFormat;
      j["version"] = kJournalVersion;
      j["source"] = e.header.source_name;
      j["source_sha256"] = e.header.source_sha256;
      j["source_bytes"] = e.header.source_bytes;
      j["records"] = e.header.records;
      break;
    case JournalOp::edit:
      j["kind"] = edit_kind_name(e.kind);
      j["id"] = e.record_id;
      j["before"] = state_json(e.before);
      j["after"] = state_json(e.after);
      break;
    case JournalOp::undo:
    case JournalOp::redo: j["of"] = e.of; break;
  }
  return j.dump();
}

JournalEntry entry_from_payload(const std::string& payload, const std::string& where) {
  ordered j;
  try {
    j = ordered::parse(payload);
  } catch (const nlohmann::json::exception& e) {
    throw JournalError(where + ": not valid JSON although its checksum holds (" + e.what() + ")");
  }
  if (!j.is_object()) throw JournalError(where + ": expected a JSON object");
  JournalEntry e;
  e.seq = need_int(j, "seq", where);
  std::string op = need_string(j, "op", where);
  if (op == "header") {
    e.op = JournalOp::header;
    if (need_string(j, "format", where) != kJournalFormat) bad(where, "format", std::string("\"") + kJournalFormat + "\"");
    int64_t version = need_int(j, "version", where);
    if (version != kJournalVersion)
      bad(where, "version", std::to_string(kJournalVersion) + " (this build reads no other; got " + std::to_string(version) + ")");
    e.header.source_name = need_string(j, "source", where);
    e.header.source_sha256 = need_string(j, "source_sha256", where);
    e.header.source_bytes = static_cast<uint64_t>(need_int(j, "source_bytes", where));
    e.header.records = static_cast<uint64_t>(need_int(j, "records", where));
  } else if (op == "edit") {
    e.op = JournalOp::edit;
    std::string kind = need_string(j, "kind", where);
    auto k = edit_kind_from_name(kind);
    if (!k) bad(where, "kind", "set_label, correct_target, change_class, flip_maneuver or edit_question (got '" + kind + "')");
    e.kind = *k;
    e.record_id = need_string(j, "id", where);
    e.before = state_from_json(need(j, "before", where), "before", where);
    e.after = state_from_json(need(j, "after", where), "after", where);
    if (e.before.record.id != e.record_id || e.after.record.id != e.record_id)
      bad(where, "before/after record.id", "the edit's id '" + e.record_id + "'");
  } else if (op == "undo" || op == "redo") {
    e.op = op == "undo" ? JournalOp::undo : JournalOp::redo;
    e.of = need_int(j, "of", where);
  } else {
    bad(where, "op", "header, edit, undo or redo (got '" + op + "')");
  }
  return e;
}

RecordLabel take_label_fields(model::QaRecord& record, const std::string& where) {
  RecordLabel label;
  if (record.extra_json.empty()) return label;
  ordered extra = ordered::parse(record.extra_json);
  if (auto it = extra.find("label_status"); it != extra.end()) {
    auto st = it->is_string() ? model::label_status_from_name(it->get<std::string>()) : std::nullopt;
    if (!st)
      throw std::runtime_error(where + " (id " + record.id + "): field 'label_status': expected unreviewed, verified, wrong, ambiguous or corrected");
    label.status = *st;
    extra.erase(it);
  }
  if (auto it = extra.find("label_note"); it != extra.end()) {
    if (!it->is_string()) throw std::runtime_error(where + " (id " + record.id + "): field 'label_note': expected a string");
    label.note = it->get<std::string>();
    extra.erase(it);
  }
  record.extra_json = extra.empty() ? "" : extra.dump();
  return label;
}

model::QaRecord with_label_fields(const model::QaRecord& record, const RecordLabel& label,
                                  const model::QaRecord* original) {
  model::QaRecord out = record;
  ordered extra = record.extra_json.empty() ? ordered::object() : ordered::parse(record.extra_json);
  extra["label_status"] = model::label_status_name(label.status);
  extra["label_note"] = label.note;
  if (original) {
    model::QaRecord before = *original, after = record;
    before.extra_json.clear();
    after.extra_json.clear();
    const ordered a = ordered::parse(model::to_json_line(before)), b = ordered::parse(model::to_json_line(after));
    ordered changed = ordered::object();
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || b.at(it.key()) != it.value()) changed[it.key()] = it.value();
    if (!changed.empty()) extra["label_original"] = changed;
  }
  out.extra_json = extra.dump();
  return out;
}

}  // namespace app
