#include "app/studio/annotation/journal_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "annotation_fixtures.h"

namespace app {
namespace {

using testing::read_text;
using testing::TempDir;
using testing::write_text;

TEST(JournalLine, SealAndUnseal) {
  std::string line = seal_line(R"({"seq":1,"op":"undo","of":3})");
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  EXPECT_NE(line.find(R"("of":3,"crc":")"), std::string::npos);
  auto payload = unseal_line(line);
  ASSERT_TRUE(payload);
  EXPECT_EQ(*payload, R"({"seq":1,"op":"undo","of":3})");
}

TEST(JournalLine, AnyChangedByteFailsTheCheck) {
  std::string line = seal_line(R"({"seq":1,"op":"undo","of":3})");
  line.pop_back();
  for (size_t i = 0; i < line.size(); ++i) {
    std::string bad = line;
    bad[i] = bad[i] == '7' ? '8' : '7';
    EXPECT_FALSE(unseal_line(bad)) << "byte " << i;
  }
  EXPECT_FALSE(unseal_line(line.substr(0, line.size() - 1)));
  EXPECT_FALSE(unseal_line(""));
}

TEST(JournalLine, RefusesMultiLinePayload) {
  EXPECT_THROW(seal_line("{\"a\":\n1}"), std::invalid_argument);
  EXPECT_THROW(seal_line("{}"), std::invalid_argument);
}

TEST(JournalFile, CreateAppendReopen) {
  TempDir dir;
  std::string path = dir.file("j");
  {
    JournalFile j = JournalFile::create(path, R"({"seq":0})");
    j.append(R"({"seq":1})");
    j.append(R"({"seq":2})");
  }
  std::vector<std::string> payloads, warnings;
  JournalFile j = JournalFile::open(path, payloads, warnings);
  EXPECT_EQ(payloads, (std::vector<std::string>{R"({"seq":0})", R"({"seq":1})", R"({"seq":2})"}));
  EXPECT_TRUE(warnings.empty());
  EXPECT_THROW(JournalFile::create(path, R"({"seq":0})"), JournalError);
  // No temporary file left beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(JournalFile, TornLastLineIsCutOffAndAppendingContinues) {
  TempDir dir;
  std::string path = dir.file("j");
  {
    JournalFile j = JournalFile::create(path, R"({"seq":0})");
    j.append(R"({"seq":1})");
  }
  std::string intact = read_text(path);
  std::string torn = seal_line(R"({"seq":2,"op":"edit"})");
  write_text(path, intact + torn.substr(0, torn.size() / 2));  // a crash mid-write
  {
    std::vector<std::string> payloads, warnings;
    JournalFile j = JournalFile::open(path, payloads, warnings);
    EXPECT_EQ(payloads.size(), 2u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("line 3 is incomplete"), std::string::npos) << warnings[0];
    EXPECT_EQ(read_text(path), intact + torn.substr(0, torn.size() / 2));  // open() changes nothing
    j.cut_torn_tail();
    EXPECT_EQ(read_text(path), intact);  // the torn tail is gone, the lines before untouched
    j.append(R"({"seq":2})");
  }
  std::vector<std::string> payloads, warnings;
  JournalFile j = JournalFile::open(path, payloads, warnings);
  EXPECT_EQ(payloads.back(), R"({"seq":2})");
  EXPECT_EQ(payloads.size(), 3u);
  EXPECT_TRUE(warnings.empty());
}

TEST(JournalFile, AppendAfterATornLineCutsItFirst) {
  TempDir dir;
  std::string path = dir.file("j");
  { JournalFile::create(path, R"({"seq":0})"); }
  write_text(path, read_text(path) + R"({"seq":1,"op)");
  {
    std::vector<std::string> payloads, warnings;
    JournalFile j = JournalFile::open(path, payloads, warnings);
    ASSERT_EQ(warnings.size(), 1u);
    j.append(R"({"seq":1})");
  }
  std::vector<std::string> payloads, warnings;
  JournalFile::open(path, payloads, warnings);
  EXPECT_EQ(payloads, (std::vector<std::string>{R"({"seq":0})", R"({"seq":1})"}));
  EXPECT_TRUE(warnings.empty());
}

TEST(JournalFile, DamagedCompleteLastLineIsIgnoredToo) {
  TempDir dir;
  std::string path = dir.file("j");
  { JournalFile::create(path, R"({"seq":0})").append(R"({"seq":1})"); }
  std::string text = read_text(path);
  text[text.size() - 5] ^= 0x01;  // inside the last line's crc
  write_text(path, text);
  std::vector<std::string> payloads, warnings;
  JournalFile::open(path, payloads, warnings);
  EXPECT_EQ(payloads, (std::vector<std::string>{R"({"seq":0})"}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("damaged"), std::string::npos);
}

TEST(JournalFile, DamagedLineBeforeTheLastIsRefusedAndKept) {
  TempDir dir;
  std::string path = dir.file("j");
  {
    JournalFile j = JournalFile::create(path, R"({"seq":0})");
    j.append(R"({"seq":1,"x":"abc"})");
    j.append(R"({"seq":2})");
  }
  std::string text = read_text(path);
  size_t at = text.find("abc");
  text[at] = 'X';
  write_text(path, text);
  std::vector<std::string> payloads, warnings;
  try {
    JournalFile::open(path, payloads, warnings);
    FAIL() << "expected JournalError";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(path), text);  // nothing cut: the user decides what to do with it
}

TEST(JournalFile, SecondOpenWhileHeldIsRefused) {
  TempDir dir;
  std::string path = dir.file("j");
  JournalFile first = JournalFile::create(path, R"({"seq":0})");
  std::vector<std::string> payloads, warnings;
  EXPECT_THROW(JournalFile::open(path, payloads, warnings), JournalError);
  first = JournalFile();  // released
  EXPECT_NO_THROW(JournalFile::open(path, payloads, warnings));
}

TEST(JournalFile, WriteFileDurablyReplacesWhole) {
  TempDir dir;
  std::string path = dir.file("out.jsonl");
  write_file_durably(path, "old\n");
  write_file_durably(path, "new content\n");
  EXPECT_EQ(read_text(path), "new content\n");
}

}  // namespace
}  // namespace app
