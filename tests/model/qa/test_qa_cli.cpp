// `spatiallidar qa` end to end on a small simulated dataroot: identical output for
// --jobs 1/2, shards that concatenate to the whole, statistics files, and bad input that
// exits non-zero without leaving an output file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kCli = SL_CLI_PATH;

int sh(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class QaCli : public ::testing::Test {
 protected:
  static fs::path dir;
  static bool have_sim;
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("sl_qa_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    have_sim = sh(kCli + " sim --out " + (dir / "root").string() + " --scenes 4 --frames 3 --seed 5 --quiet") == 0;
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  std::string root() const { return (dir / "root").string(); }
  std::string qa(const std::string& out, const std::string& extra = "") const {
    return kCli + " qa --dataroot " + root() + " --out " + (dir / out).string() + " --seed 9 " + extra;
  }
};
fs::path QaCli::dir;
bool QaCli::have_sim = false;

}  // namespace

TEST_F(QaCli, JobsAndShardsGiveTheSameFile) {
  if (!have_sim) GTEST_SKIP() << "spatiallidar sim is not built here";
  ASSERT_EQ(sh(qa("j1.jsonl", "--jobs 1 --stats " + (dir / "stats.md").string())), 0);
  ASSERT_EQ(sh(qa("j2.jsonl", "--jobs 2")), 0);
  const std::string whole = slurp(dir / "j1.jsonl");
  EXPECT_FALSE(whole.empty());
  EXPECT_EQ(slurp(dir / "j2.jsonl"), whole);
  std::string cat;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(sh(qa("s" + std::to_string(i) + ".jsonl", "--jobs 2 --shard " + std::to_string(i) + "/3")), 0);
    cat += slurp(dir / ("s" + std::to_string(i) + ".jsonl"));
  }
  EXPECT_EQ(cat, whole);

  // Statistics: Markdown table and the same numbers as JSON beside it.
  const std::string md = slurp(dir / "stats.md");
  EXPECT_NE(md.find("| localization |"), std::string::npos);
  EXPECT_NE(md.find("clearance"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(dir / "stats.json"));
  long lines = 0, total = 0;
  for (char c : whole) lines += c == '\n';
  for (const auto& [split, row] : j.at("records").items()) total += row.at("total").get<long>();
  EXPECT_EQ(total, lines);
  EXPECT_EQ(j.at("keyframes").get<long>(), 12);
  EXPECT_TRUE(j.at("filters").at("single_step_pairs").contains("ambiguity"));
}

// The independent checker (shared/tools/check_qa.py beside the repository, or $SL_CHECK_QA)
// agrees with every record and finds full coverage; skipped where it is not available.
TEST_F(QaCli, IndependentCheckerFindsNoViolation) {
  if (!have_sim) GTEST_SKIP() << "spatiallidar sim is not built here";
  const char* env = std::getenv("SL_CHECK_QA");
  const fs::path checker = env ? fs::path(env) : fs::path(SL_SOURCE_DIR) / ".." / "shared" / "tools" / "check_qa.py";
  if (!fs::exists(checker) || sh("python3 --version") != 0) GTEST_SKIP() << "no " << checker;
  ASSERT_EQ(sh(qa("checked.jsonl", "--jobs 2 --single-step 50 --multi-step 50 --localization 8")), 0);
  EXPECT_EQ(sh("python3 " + checker.string() + " --dataroot " + root() + " --qa " + (dir / "checked.jsonl").string()),
            0);
}

TEST_F(QaCli, BadInputLeavesNoFile) {
  if (!have_sim) GTEST_SKIP() << "spatiallidar sim is not built here";
  const fs::path out = dir / "bad.jsonl";
  fs::create_directories(dir / "empty");
  EXPECT_NE(sh(kCli + " qa --dataroot " + (dir / "empty").string() + " --out " + out.string()), 0);
  EXPECT_NE(sh(qa("bad.jsonl", "--version v1.0-nope")), 0);
  EXPECT_NE(sh(qa("bad.jsonl", "--format lidar")), 0);
  EXPECT_NE(sh(qa("bad.jsonl", "--shard 2/2")), 0);
  // A corrupt table: truncate sample_annotation.json in a copy of the dataroot.
  const fs::path broken = dir / "broken";
  fs::copy(root(), broken, fs::copy_options::recursive);
  const fs::path ann = broken / "v1.0-sim" / "sample_annotation.json";
  const std::string text = slurp(ann);
  std::ofstream(ann, std::ios::trunc) << text.substr(0, text.size() / 2);
  EXPECT_NE(sh(kCli + " qa --dataroot " + broken.string() + " --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST_F(QaCli, AllItemsIsEveryCapAtItsLargest) {
  if (!have_sim) GTEST_SKIP() << "spatiallidar sim is not built here";
  ASSERT_EQ(sh(qa("default.jsonl")), 0);
  ASSERT_EQ(sh(qa("all.jsonl", "--all-items")), 0);
  ASSERT_EQ(sh(qa("max.jsonl", "--localization 8 --object-identification 1000 --object-identification-prob 1 "
                               "--single-step 100000 --multi-step 100000 --maneuver 3")), 0);
  const std::string all = slurp(dir / "all.jsonl");
  EXPECT_EQ(all, slurp(dir / "max.jsonl"));
  auto lines = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };
  EXPECT_GT(lines(all), 3 * lines(slurp(dir / "default.jsonl")));
}
