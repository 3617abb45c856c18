// model/output_file: outputs never replace inputs, non-regular files or leave temp files behind.
#include "model/output_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

class OutputFileTest : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return dir_.at(name); }
  void put(const std::string& name, const std::string& text) const { std::ofstream(at(name)) << text; }
  std::string get(const std::string& name) const {
    std::ifstream in(at(name));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Names in the folder other than `keep`: what a failed write left behind.
  std::vector<std::string> others(const std::vector<std::string>& keep) const {
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir_.path())) {
      const std::string n = e.path().filename().string();
      if (std::find(keep.begin(), keep.end(), n) == keep.end()) left.push_back(n);
    }
    return left;
  }
  std::string refusal(const std::string& out, const std::vector<std::string>& inputs) const {
    try {
      model::write_output(out, "new", inputs);
    } catch (const model::OutputError& e) {
      return e.what();
    }
    return "";
  }
  test_support::TempDir dir_{"output_file"};
};

TEST_F(OutputFileTest, WritesAndReplacesARegularFileLeavingNoTempFile) {
  model::write_output(at("a.txt"), "first");
  model::write_output(at("a.txt"), "second");
  EXPECT_EQ(get("a.txt"), "second");
  EXPECT_TRUE(others({"a.txt"}).empty());
}

TEST_F(OutputFileTest, RefusesAnInputByNameSymlinkAndHardLinkNamingBoth) {
  put("qa.jsonl", "input");
  fs::create_symlink(at("qa.jsonl"), at("alias.jsonl"));
  fs::create_hard_link(at("qa.jsonl"), at("hard.jsonl"));
  for (const std::string out : {"qa.jsonl", "alias.jsonl", "hard.jsonl"}) {
    const std::string msg = refusal(at(out), {at("other"), at("qa.jsonl")});
    EXPECT_NE(msg.find(at(out)), std::string::npos) << msg;
    EXPECT_NE(msg.find(at("qa.jsonl")), std::string::npos) << msg;
    EXPECT_NE(msg.find("input"), std::string::npos) << msg;
  }
  // An input given through a link is the same file too.
  EXPECT_NE(refusal(at("qa.jsonl"), {at("alias.jsonl")}), "");
  EXPECT_EQ(get("qa.jsonl"), "input");
  EXPECT_EQ(others({"qa.jsonl", "alias.jsonl", "hard.jsonl"}).size(), 0u);
}

TEST_F(OutputFileTest, RefusesFoldersFifosAndDevicesAndMissingFolders) {
  fs::create_directories(at("sub"));
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  EXPECT_NE(refusal(at("sub"), {}).find("folder"), std::string::npos);
  EXPECT_NE(refusal(at("fifo"), {}).find("FIFO"), std::string::npos);
  EXPECT_NE(refusal("/dev/null", {}).find("character device"), std::string::npos);
  EXPECT_NE(refusal(at("missing/out.json"), {}).find("does not exist"), std::string::npos);
  struct stat s{};
  ASSERT_EQ(::stat(at("fifo").c_str(), &s), 0);
  EXPECT_TRUE(S_ISFIFO(s.st_mode));
  EXPECT_TRUE(others({"sub", "fifo"}).empty());
}

TEST_F(OutputFileTest, ASymlinkPlantedAtTheOldTempNameIsNotFollowed) {
  put("victim", "keep me");
  fs::create_symlink(at("victim"), at("out.json.tmp"));
  model::write_output(at("out.json"), "report");
  EXPECT_EQ(get("victim"), "keep me");
  EXPECT_EQ(get("out.json"), "report");
  EXPECT_TRUE(fs::is_symlink(at("out.json.tmp")));
}

TEST_F(OutputFileTest, AFailedWriteKeepsTheOldContentAndLeavesNothing) {
  put("out.bin", "old");
  // RLIMIT_FSIZE stands in for a full disk: write() fails with EFBIG once past the limit.
  struct rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto prev = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string err;
  try {
    model::write_output(at("out.bin"), std::string(100000, 'x'));
  } catch (const model::OutputError& e) {
    err = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, prev);
  EXPECT_NE(err.find(at("out.bin")), std::string::npos) << err;
  EXPECT_NE(err.find("write failed"), std::string::npos) << err;
  EXPECT_EQ(get("out.bin"), "old");
  EXPECT_TRUE(others({"out.bin"}).empty());
}

// `bulk` skips only the fsyncs: the content, the refusals and a failed write behave as `synced`.
TEST_F(OutputFileTest, BulkDurabilityKeepsEveryCheckButTheDiskWait) {
  put("scan.bin", "old");
  {
    model::OutputFile f(at("scan.bin"), {}, model::Durability::bulk);
    f.write("new points");
    EXPECT_EQ(get("scan.bin"), "old") << "nothing replaces the file before commit";
    f.commit();
  }
  EXPECT_EQ(get("scan.bin"), "new points");
  EXPECT_TRUE(others({"scan.bin"}).empty());
  EXPECT_THROW(model::OutputFile(at("scan.bin"), {at("scan.bin")}, model::Durability::bulk), model::OutputError);
  fs::create_directory(at("folder"));
  EXPECT_THROW(model::OutputFile(at("folder"), {}, model::Durability::bulk), model::OutputError);

  struct rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto prev = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool failed = false;
  try {
    model::OutputFile f(at("scan.bin"), {}, model::Durability::bulk);
    f.write(std::string(100000, 'x'));
    f.commit();
  } catch (const model::OutputError&) {
    failed = true;
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, prev);
  EXPECT_TRUE(failed);
  EXPECT_EQ(get("scan.bin"), "new points");
  EXPECT_TRUE(others({"scan.bin", "folder"}).empty());
}

TEST_F(OutputFileTest, AnUncommittedStreamLeavesNothingAndACommittedOneReplaces) {
  {
    model::OutputFile f(at("traces.jsonl"));
    f.write("line 1\n");
    EXPECT_EQ(others({}).size(), 1u);  // only the temp file
  }
  EXPECT_TRUE(others({}).empty());
  model::OutputFile f(at("traces.jsonl"));
  f.write("line 1\n");
  f.write(std::string("line 2\n"));
  EXPECT_EQ(f.bytes_written(), 14u);
  f.commit();
  EXPECT_EQ(get("traces.jsonl"), "line 1\nline 2\n");
  EXPECT_THROW(f.write("late"), model::OutputError);
  EXPECT_TRUE(others({"traces.jsonl"}).empty());
}

TEST_F(OutputFileTest, CommitNewFailsWhenTheNameExists) {
  model::OutputFile a(at("journal")), b(at("journal"));
  a.write("a");
  b.write("b");
  EXPECT_TRUE(a.commit_new());
  EXPECT_FALSE(b.commit_new());
  EXPECT_EQ(get("journal"), "a");
  EXPECT_TRUE(others({"journal"}).empty());
}

TEST_F(OutputFileTest, TwoOutputsOfOneCommandMustDiffer) {
  put("x.json", "");
  fs::create_symlink(at("x.json"), at("y.json"));
  EXPECT_THROW(model::check_outputs({at("x.json"), at("y.json")}, {}), model::OutputError);
  EXPECT_THROW(model::check_outputs({at("new.md"), (dir_.path() / "." / "new.md").string()}, {}), model::OutputError);
  EXPECT_NO_THROW(model::check_outputs({at("x.json"), at("new.md")}, {at("missing-input")}));
}

}  // namespace
