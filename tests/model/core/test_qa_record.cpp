#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "model/qa_record.h"
#include "test_support/temp_dir.h"

namespace {

model::QaRecord single_step_record() {
  model::QaRecord r;
  r.id = "tok/single_step/0";
  r.dataset = "sim";
  r.split = "val";
  r.sample_token = "tok";
  r.lidar_path = "samples/LIDAR_TOP/x.pcd.bin";
  r.task = model::Task::single_step;
  r.question = "What is in front of the car at (3.25, 10.50)?";
  r.answer = "truck <loc>";
  r.target = model::QaObject{"truck", {3.1234567891, 18.5}, "ann-t"};
  r.reference = model::QaObject{"car", {3.2, 10.4}, "ann-r"};
  r.relations = {"front"};
  return r;
}

}  // namespace

TEST(QaRecord, JsonLineKeepsSpecFieldOrderAndNulls) {
  std::string line = model::to_json_line(single_step_record());
  EXPECT_EQ(line.rfind("{\"id\":\"tok/single_step/0\",\"dataset\":\"sim\",\"split\":\"val\"", 0), 0u) << line;
  EXPECT_NE(line.find("\"intermediate\":null"), std::string::npos);
  EXPECT_NE(line.find("\"query_xy\":null,\"maneuver\":null,\"feasible\":null"), std::string::npos);
}

TEST(QaRecord, RoundTripIsExact) {
  auto r = single_step_record();
  r.extra_json = R"({"label_status":"verified"})";
  auto back = model::qa_from_json_line(model::to_json_line(r), "mem:1");
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.task, model::Task::single_step);
  ASSERT_TRUE(back.target.has_value());
  EXPECT_EQ(back.target->xy[0], r.target->xy[0]);  // bit-exact double round trip
  EXPECT_EQ(back.reference->annotation_token, "ann-r");
  EXPECT_FALSE(back.intermediate.has_value());
  EXPECT_EQ(back.relations, r.relations);
  EXPECT_EQ(back.extra_json, R"({"label_status":"verified"})");
}

TEST(QaRecord, BadFieldsAreNamed) {
  auto line = model::to_json_line(single_step_record());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = line;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  try {
    model::qa_from_json_line(with("\"task\":\"single_step\"", "\"task\":\"dance\""), "qa.jsonl:7");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("qa.jsonl:7"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'task'"), std::string::npos);
  }
  EXPECT_THROW(model::qa_from_json_line(with("\"relations\":[\"front\"]", "\"relations\":[\"up\"]"), "x"),
               std::runtime_error);
  EXPECT_THROW(model::qa_from_json_line(with("\"xy\":[3.1234567891,18.5]", "\"xy\":[1]"), "x"), std::runtime_error);
  EXPECT_THROW(model::qa_from_json_line("{\"id\": 3", "x"), std::runtime_error);
  EXPECT_THROW(model::qa_from_json_line("[1,2]", "x"), std::runtime_error);
}

TEST(QaRecord, FileRoundTripIsAtomicAndNamesTheLine) {
  const test_support::TempDir tmp("qa_record");
  const auto dir = tmp.path();
  auto path = (dir / "qa.jsonl").string();
  std::vector<model::QaRecord> recs = {single_step_record(), single_step_record()};
  recs[1].id = "tok/single_step/1";
  model::write_qa_jsonl(path, recs);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  auto back = model::read_qa_jsonl(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].id, "tok/single_step/1");
  { std::ofstream(path, std::ios::app) << "{broken\n"; }
  try {
    model::read_qa_jsonl(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("qa.jsonl:3"), std::string::npos) << e.what();
  }
}

namespace {

std::string qa_refusal(const std::string& line) {
  try {
    model::qa_from_json_line(line, "qa.jsonl:4");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(QaRecord, NumbersOutOfRangeAndEmptyQuestionsAreRefusedWithFileAndLine) {
  const std::string line = model::to_json_line(single_step_record());
  for (const auto& [from, to, field] : std::vector<std::array<std::string, 3>>{
           {"18.5]", "1e999]", "qa.jsonl:4"},              // nlohmann's overflow error, given a line
           {"18.5]", "1e300]", "field 'target.xy'"},       // finite but no scan is that large
           {"18.5]", "\"18.5\"]", "field 'target.xy'"},    // a string where a number belongs
           {"What is in front of the car at (3.25, 10.50)?", " \\t ", "field 'question'"},
           {"What is in front of the car at (3.25, 10.50)?", "", "field 'question'"},
           {"\"tok/single_step/0\"", "\"\"", "field 'id'"}}) {
    const std::string msg = qa_refusal(replaced(line, from, to));
    EXPECT_EQ(msg.rfind("qa.jsonl:4", 0), 0u) << to << ": " << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << to << ": " << msg;
  }
}

TEST(QaRecord, ADuplicateIdIsRefusedNamingBothLines) {
  const test_support::TempDir tmp("qa_dup");
  const auto dir = tmp.path();
  const auto path = (dir / "qa.jsonl").string();
  const std::string line = model::to_json_line(single_step_record());
  std::ofstream(path) << line << "\n\n" << replaced(line, "single_step/0", "single_step/1") << "\n" << line << "\n";
  try {
    model::read_qa_jsonl(path);
    ADD_FAILURE() << "duplicate id accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("qa.jsonl:4: field 'id'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("already at line 1"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir / "folder.jsonl");
  EXPECT_THROW(model::read_qa_jsonl((dir / "folder.jsonl").string()), std::runtime_error);
}
