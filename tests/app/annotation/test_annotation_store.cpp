#include "app/studio/annotation/annotation_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "annotation_fixtures.h"
#include "app/studio/annotation/checksums.h"

namespace app {
namespace {

using model::LabelStatus;
using model::ObjectClass;
using testing::box;
using testing::read_text;
using testing::TempDir;
using testing::write_sample_qa;
using testing::write_text;

// Everything the store shows, as one comparable string per record.
std::vector<std::string> snapshot(const AnnotationStore& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size(); ++i)
    out.push_back(model::to_json_line(s.record(i)) + " | " + model::label_status_name(s.label(i).status) + " | " +
                  s.label(i).note);
  out.push_back("undo: " + s.undo_description() + " redo: " + s.redo_description());
  return out;
}

size_t line_count(const std::string& path) {
  std::string t = read_text(path);
  return static_cast<size_t>(std::count(t.begin(), t.end(), '\n'));
}

struct StoreTest : ::testing::Test {
  TempDir dir;
  std::string qa = dir.file("qa.jsonl");
  std::string qa_bytes = write_sample_qa(qa);
  size_t loc = 0, oid = 1, single = 2, multi = 3, man = 4;
};

TEST_F(StoreTest, NewJournalHasAHeaderNamingTheSource) {
  AnnotationStore s(qa);
  EXPECT_EQ(s.journal_path(), qa + ".journal");
  EXPECT_EQ(s.size(), 5u);
  EXPECT_EQ(s.saved_seq(), 0);
  EXPECT_EQ(s.replayed(), 0);
  std::string j = read_text(s.journal_path());
  EXPECT_EQ(line_count(s.journal_path()), 1u);
  EXPECT_NE(j.find("\"op\":\"header\""), std::string::npos);
  EXPECT_NE(j.find(sha256_hex(qa_bytes)), std::string::npos);
  EXPECT_NE(j.find("\"source\":\"qa.jsonl\""), std::string::npos);
  EXPECT_EQ(s.status_counts()[0], 5);
}

TEST_F(StoreTest, EachEditKindIsAppliedAndJournaled) {
  AnnotationStore s(qa);
  EXPECT_EQ(s.set_label(single, LabelStatus::wrong, "bus is behind"), 1);
  EXPECT_EQ(s.label(single).status, LabelStatus::wrong);
  EXPECT_EQ(s.correct_target(single, box(ObjectClass::truck, "vehicle.truck", 0.5, 15.0, "box-truck2")), 2);
  EXPECT_EQ(s.record(single).target->annotation_token, "box-truck2");
  EXPECT_EQ(s.record(single).answer, "truck <loc>");
  EXPECT_EQ(s.change_class(oid, ObjectClass::bus), 3);
  EXPECT_EQ(s.record(oid).answer, "bus");
  EXPECT_EQ(s.flip_maneuver(man), 4);
  EXPECT_EQ(s.record(man).answer, "no");
  EXPECT_EQ(s.edit_question(multi, "What is to the left of the object in front of the car at (1.50, 8.00)?"), 5);
  EXPECT_EQ(s.saved_seq(), 5);
  EXPECT_EQ(line_count(s.journal_path()), 6u);
  EXPECT_TRUE(s.corrected(single));
  EXPECT_FALSE(s.corrected(loc));
  EXPECT_EQ(s.original(single).answer, "bus <loc>");
  EXPECT_EQ(s.status_counts()[static_cast<int>(LabelStatus::wrong)], 1);
  // The source QA file is never written.
  EXPECT_EQ(read_text(qa), qa_bytes);
}

TEST_F(StoreTest, NoOpEditWritesNothing) {
  AnnotationStore s(qa);
  EXPECT_EQ(s.set_label(loc, LabelStatus::unreviewed, ""), 0);
  EXPECT_EQ(s.edit_question(loc, s.record(loc).question), 0);
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(line_count(s.journal_path()), 1u);
}

TEST_F(StoreTest, RefusedEditWritesNothing) {
  AnnotationStore s(qa);
  EXPECT_THROW(s.flip_maneuver(loc), std::invalid_argument);
  EXPECT_THROW(s.change_class(man, ObjectClass::car), std::invalid_argument);
  EXPECT_THROW(s.set_label(99, LabelStatus::verified, ""), std::out_of_range);
  EXPECT_EQ(line_count(s.journal_path()), 1u);
  EXPECT_EQ(s.saved_seq(), 0);
}

TEST_F(StoreTest, UndoRedoSequence) {
  AnnotationStore s(qa);
  auto start = snapshot(s);
  EXPECT_FALSE(s.undo());
  EXPECT_FALSE(s.redo());
  s.set_label(loc, LabelStatus::verified, "ok");
  s.change_class(single, ObjectClass::truck);
  auto after_two = snapshot(s);
  EXPECT_EQ(s.undo_description(), "change_class s0/single_step/0");

  EXPECT_EQ(s.undo(), single);
  EXPECT_EQ(s.record(single).answer, "bus <loc>");
  EXPECT_EQ(s.undo(), loc);
  EXPECT_EQ(s.label(loc).status, LabelStatus::unreviewed);
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(snapshot(s).front(), start.front());

  EXPECT_EQ(s.redo(), loc);
  EXPECT_EQ(s.redo(), single);
  EXPECT_FALSE(s.can_redo());
  EXPECT_EQ(snapshot(s), after_two);

  // A new edit after an undo drops the redo branch.
  s.undo();
  EXPECT_TRUE(s.can_redo());
  s.flip_maneuver(man);
  EXPECT_FALSE(s.can_redo());
  EXPECT_EQ(s.record(single).answer, "bus <loc>");
  EXPECT_EQ(s.undo(), man);
  EXPECT_EQ(s.undo(), loc);
  EXPECT_FALSE(s.can_undo());
  // Undo and redo are journaled: header + 2 edits, 2 undo, 2 redo, 1 undo, 1 edit, 2 undo.
  EXPECT_EQ(line_count(s.journal_path()), 11u);
  EXPECT_EQ(s.saved_seq(), 10);
}

TEST_F(StoreTest, ReplayEqualsLiveState) {
  std::vector<std::string> live;
  {
    AnnotationStore s(qa);
    s.set_label(loc, LabelStatus::verified, "checked in the BEV");
    s.correct_target(single, box(ObjectClass::truck, "vehicle.truck", 0.5, 15.0, "box-truck2"));
    s.change_class(single, ObjectClass::trailer);
    s.undo();
    s.edit_question(multi, "What is \"left\" of it?\tuni\u00e7ode");
    s.flip_maneuver(man);
    s.undo();
    s.redo();
    s.undo();
    s.set_label(oid, LabelStatus::ambiguous, "two trucks overlap");
    s.undo();
    live = snapshot(s);
  }
  AnnotationStore r(qa);
  EXPECT_EQ(r.replayed(), 11);
  EXPECT_TRUE(r.warnings().empty());
  EXPECT_EQ(snapshot(r), live);
  // The undo history survives too: undoing everything returns to the source.
  while (r.can_undo()) r.undo();
  for (size_t i = 0; i < r.size(); ++i) EXPECT_FALSE(r.corrected(i)) << i;
  EXPECT_EQ(r.status_counts()[0], 5);
  EXPECT_TRUE(r.can_redo());
}

TEST_F(StoreTest, TornLastLineIsIgnoredWithAWarning) {
  std::vector<std::string> before_last;
  {
    AnnotationStore s(qa);
    s.set_label(loc, LabelStatus::verified, "a");
    s.flip_maneuver(man);
    before_last = snapshot(s);
    s.edit_question(single, "What is behind the car at (1.50, 8.25)?");
  }
  // A crash while writing the last line: only part of it reached the disk.
  std::string j = read_text(qa + ".journal");
  size_t last_start = j.rfind('\n', j.size() - 2) + 1;
  write_text(qa + ".journal", j.substr(0, last_start + (j.size() - last_start) / 2));
  {
    AnnotationStore s(qa);
    ASSERT_EQ(s.warnings().size(), 1u);
    EXPECT_NE(s.warnings()[0].find("line 4 is incomplete"), std::string::npos) << s.warnings()[0];
    EXPECT_EQ(snapshot(s), before_last);
    EXPECT_EQ(s.saved_seq(), 2);
    EXPECT_EQ(s.set_label(oid, LabelStatus::wrong, "b"), 3);  // continues on a clean line
  }
  AnnotationStore s(qa);
  EXPECT_TRUE(s.warnings().empty());
  EXPECT_EQ(s.label(oid).status, LabelStatus::wrong);
  EXPECT_EQ(s.label(loc).note, "a");
}

TEST_F(StoreTest, JournalOfAnotherQaFileIsRefused) {
  { AnnotationStore(qa).set_label(loc, LabelStatus::verified, ""); }
  // The QA file changes under the journal (regenerated with another seed, say).
  std::string changed = qa_bytes;
  changed.replace(changed.find(R"("split":"val")"), 13, R"("split":"train")");
  write_text(qa, changed);
  write_text(qa + ".journal", read_text(qa + ".journal") + R"({"seq":2,"op":"ed)");  // and a torn tail
  std::string journal_before = read_text(qa + ".journal");
  try {
    AnnotationStore s(qa);
    FAIL() << "expected JournalError";
  } catch (const JournalError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("belongs to a different QA file"), std::string::npos) << msg;
    EXPECT_NE(msg.find(sha256_hex(qa_bytes)), std::string::npos) << msg;
  }
  EXPECT_EQ(read_text(qa + ".journal"), journal_before);  // left for the user to sort out, torn tail and all
}

TEST_F(StoreTest, JournalCopiedBesideAnotherFileIsRefused) {
  { AnnotationStore(qa).set_label(loc, LabelStatus::verified, ""); }
  std::string other = dir.file("other.jsonl");
  auto records = testing::sample_records();
  records.pop_back();
  std::string text;
  for (const auto& r : records) text += model::to_json_line(r) + "\n";
  write_text(other, text);
  std::filesystem::copy_file(qa + ".journal", other + ".journal");
  EXPECT_THROW(AnnotationStore{other}, JournalError);
}

TEST_F(StoreTest, InconsistentUndoLineIsRefused) {
  { AnnotationStore(qa).set_label(loc, LabelStatus::verified, ""); }
  std::string j = read_text(qa + ".journal");
  write_text(qa + ".journal", j + seal_line(R"({"seq":2,"op":"undo","of":7})"));
  try {
    AnnotationStore s(qa);
    FAIL() << "expected JournalError";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("'of': expected 1, got 7"), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, SequenceGapIsRefused) {
  { AnnotationStore(qa).set_label(loc, LabelStatus::verified, ""); }
  std::string j = read_text(qa + ".journal");
  write_text(qa + ".journal", j + seal_line(R"({"seq":5,"op":"undo","of":1})"));
  EXPECT_THROW(AnnotationStore{qa}, JournalError);
}

TEST_F(StoreTest, SecondStoreOnTheSameFileIsRefusedWhileTheFirstIsOpen) {
  AnnotationStore first(qa);
  EXPECT_THROW(AnnotationStore{qa}, JournalError);
}

TEST_F(StoreTest, ASymlinkAliasSharesTheJournalAndItsLock) {
  const std::string alias = dir.file("alias.jsonl");
  std::filesystem::create_directories(dir.file("sub"));
  const std::string dotted = dir.file("sub") + "/../qa.jsonl";
  std::filesystem::create_symlink(qa, alias);
  AnnotationStore s(qa);
  s.set_label(loc, LabelStatus::wrong, "");
  EXPECT_EQ(AnnotationStore::journal_path_for(alias), s.journal_path());
  EXPECT_EQ(AnnotationStore::journal_path_for(dotted), s.journal_path());
  EXPECT_THROW(AnnotationStore{alias}, JournalError);
  EXPECT_THROW(AnnotationStore{dotted}, JournalError);
  EXPECT_FALSE(std::filesystem::exists(alias + ".journal"));
}

TEST_F(StoreTest, DuplicateIdsAreRefused) {
  std::string dup = dir.file("dup.jsonl");
  std::string line = qa_bytes.substr(0, qa_bytes.find('\n') + 1);
  write_text(dup, line + line);
  EXPECT_THROW(AnnotationStore{dup}, std::runtime_error);
}

TEST_F(StoreTest, AStoreOverAFileAlreadyReadUsesThatReadNotTheFileAsItIsNow) {
  // The studio reads the QA file once for its records and its labels. A file that changes
  // after that read does not reach the store: the journal is tied to the bytes that were read.
  const model::QaFile file = model::read_qa_file(qa);
  std::string changed = qa_bytes.substr(0, qa_bytes.find('\n') + 1);  // one record left
  write_text(qa, changed);
  {
    AnnotationStore s(file);
    EXPECT_EQ(s.size(), 5u);
    EXPECT_NE(read_text(s.journal_path()).find(sha256_hex(qa_bytes)), std::string::npos);
    EXPECT_EQ(s.set_label(single, LabelStatus::verified, ""), 1);
  }
  // Opened from the file as it is now, the journal belongs to the earlier bytes: refused.
  EXPECT_THROW(AnnotationStore{qa}, JournalError);
  write_text(qa, qa_bytes);
  AnnotationStore again(qa);
  EXPECT_EQ(again.replayed(), 1);
  EXPECT_EQ(again.label(single).status, LabelStatus::verified);
}

TEST_F(StoreTest, LabelFieldErrorsNameTheLineTheRecordIsOn) {
  std::string bad = dir.file("bad.jsonl");
  std::string first = qa_bytes.substr(0, qa_bytes.find('\n') + 1);
  std::string second = qa_bytes.substr(first.size(), qa_bytes.find('\n', first.size()) + 1 - first.size());
  const auto brace = second.rfind('}');
  second.insert(brace, ",\"label_status\":\"maybe\"");
  write_text(bad, first + "\n\n" + second);  // two blank lines: the record is on line 4
  try {
    AnnotationStore s(bad);
    FAIL() << "a label_status outside the five statuses is refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("label_status"), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, ExportCarriesLabelsAndCorrections) {
  AnnotationStore s(qa);
  s.set_label(single, LabelStatus::wrong, "wrong bus");
  s.change_class(oid, ObjectClass::bus);
  s.set_label(oid, LabelStatus::verified, "fixed");
  s.set_label(multi, LabelStatus::ambiguous, "");
  std::string out = dir.file("qa.corrected.jsonl");
  s.export_qa(out);
  auto records = model::read_qa_jsonl(out);
  ASSERT_EQ(records.size(), 5u);
  EXPECT_EQ(records[oid].answer, "bus");
  // An edited record is exported as corrected, verified or not, with its original values.
  const std::string original_answer = s.original(oid).answer;
  ASSERT_NE(original_answer, "bus");
  EXPECT_NE(records[oid].extra_json.find(R"("label_status":"corrected")"), std::string::npos) << records[oid].extra_json;
  EXPECT_NE(records[oid].extra_json.find(R"("label_note":"fixed")"), std::string::npos);
  EXPECT_NE(records[oid].extra_json.find(R"("label_original":{)"), std::string::npos) << records[oid].extra_json;
  EXPECT_NE(records[oid].extra_json.find(R"("answer":")" + original_answer + "\""), std::string::npos)
      << records[oid].extra_json;
  EXPECT_EQ(records[oid].extra_json.find(R"("id":)"), std::string::npos) << "only the changed fields";
  // ... while a record marked wrong or ambiguous keeps that status, edited or not.
  EXPECT_NE(records[single].extra_json.find(R"("label_status":"wrong")"), std::string::npos);
  EXPECT_EQ(records[single].extra_json.find("label_original"), std::string::npos);
  EXPECT_NE(records[loc].extra_json.find(R"("label_status":"unreviewed")"), std::string::npos);
  EXPECT_NE(records[multi].extra_json.find(R"("source_run":"test")"), std::string::npos);  // other extras kept
  EXPECT_NE(records[multi].extra_json.find(R"("label_status":"ambiguous")"), std::string::npos);
  EXPECT_EQ(read_text(qa), qa_bytes);

  ExportOptions no_wrong;
  no_wrong.include_wrong = false;
  s.export_qa(out, no_wrong);
  records = model::read_qa_jsonl(out);
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) EXPECT_NE(r.id, s.record(single).id);

  // The exported file opens as a source with its labels; the original values stay with the
  // record.
  AnnotationStore again(out);
  EXPECT_EQ(again.label(oid).status, LabelStatus::corrected);
  EXPECT_EQ(again.label(oid).note, "fixed");
  EXPECT_NE(again.record(oid).extra_json.find("label_original"), std::string::npos);
  EXPECT_EQ(again.record(loc).extra_json, "");
}

TEST_F(StoreTest, ExportRefusesTheSourceAndTheJournal) {
  AnnotationStore s(qa);
  EXPECT_THROW(s.export_qa(qa), std::invalid_argument);
  EXPECT_THROW(s.export_qa(dir.file("./qa.jsonl")), std::invalid_argument);
  EXPECT_THROW(s.export_qa(s.journal_path()), std::invalid_argument);
  EXPECT_EQ(read_text(qa), qa_bytes);
}

TEST_F(StoreTest, RecheckRunsTheCheckerOnTheCorrectedRecord) {
  AnnotationStore s(qa);
  s.change_class(single, ObjectClass::truck);
  model::Scene scene;
  scene.sample_token = "s0";
  std::string seen;
  RecordChecker fake = [&](const model::Scene& sc, const model::QaRecord& r) {
    seen = sc.sample_token + " " + r.answer;
    return r.answer == "truck <loc>" ? std::vector<std::string>{"target is not the nearest truck"}
                                     : std::vector<std::string>{};
  };
  EXPECT_EQ(s.recheck(single, scene, fake), (std::vector<std::string>{"target is not the nearest truck"}));
  EXPECT_EQ(seen, "s0 truck <loc>");
  s.undo();
  EXPECT_TRUE(s.recheck(single, scene, fake).empty());
  model::Scene other;
  other.sample_token = "s9";
  EXPECT_THROW(s.recheck(single, other, fake), std::invalid_argument);
}

}  // namespace
}  // namespace app
