// model::TraceIndex: summaries and on-demand loads equal the whole read, and its cache entry in
// the user's cache folder is used only while the file is unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/trace_index.h"
#include "tests/model/core/trace_samples.h"

namespace {

namespace fs = std::filesystem;

struct TraceIndexTest : ::testing::Test {
  fs::path dir, file, cache;
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) /
          ("sl_trace_index_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    file = dir / "traces.jsonl";
    cache = dir / "cache";
  }
  void TearDown() override { fs::remove_all(dir); }
  void write(const std::vector<model::Trace>& traces, model::TraceLayout layout = model::TraceLayout::scan_blocks) {
    std::ofstream(file, std::ios::binary) << model::traces_to_jsonl(traces, layout);
  }
  // A later modification time than the last write, as a file edited a second later has.
  void age_forward() { fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2)); }
};

void expect_matches(const model::TraceIndex& ix, const std::vector<model::Trace>& traces) {
  ASSERT_EQ(ix.size(), traces.size());
  float lo = 0, hi = 0;
  bool any = false;
  for (size_t i = 0; i < traces.size(); ++i) {
    EXPECT_TRUE(ix.summary(i) == model::trace_summary(traces[i])) << "summary " << i;
    EXPECT_EQ(ix.summary(i).token_c.capacity(), 0u) << "a summary holds no per-token memory";
    EXPECT_EQ(ix.summary(i).token_a.capacity(), 0u);
    EXPECT_TRUE(ix.load(i) == traces[i]) << "load " << i;
    for (float a : traces[i].token_a) {
      lo = any ? std::min(lo, a) : a;
      hi = any ? std::max(hi, a) : a;
      any = true;
    }
  }
  ASSERT_TRUE(ix.a_range().has_value());
  EXPECT_EQ(ix.a_range()->first, lo);
  EXPECT_EQ(ix.a_range()->second, hi);
}

}  // namespace

TEST_F(TraceIndexTest, SummariesAndLoadsEqualTheWholeReadInBothLayouts) {
  const auto traces = test_traces::mixed_set();
  for (auto layout : {model::TraceLayout::scan_blocks, model::TraceLayout::per_question}) {
    write(traces, layout);
    const auto ix = model::TraceIndex::open(file.string(), "");
    EXPECT_FALSE(ix.from_cache());
    expect_matches(ix, traces);
  }
}

TEST_F(TraceIndexTest, SecondOpenReadsTheCacheEntryAndGivesTheSameTraces) {
  const auto traces = test_traces::mixed_set();
  write(traces);
  const auto first = model::TraceIndex::open(file.string(), cache.string());
  EXPECT_FALSE(first.from_cache());
  EXPECT_EQ(first.cache_note(), "");
  const std::string entry = model::TraceIndex::cache_entry(cache.string(), file.string());
  ASSERT_TRUE(fs::exists(entry)) << entry;
  EXPECT_EQ(fs::path(entry).parent_path(), cache);  // in the cache folder, never beside the input
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // file + cache/
  const auto second = model::TraceIndex::open(file.string(), cache.string());
  EXPECT_TRUE(second.from_cache());
  expect_matches(second, traces);
}

TEST_F(TraceIndexTest, CacheIsRebuiltWhenTheFileChanges) {
  std::mt19937 rng(11);
  write(test_traces::mixed_set());
  ASSERT_FALSE(model::TraceIndex::open(file.string(), cache.string()).from_cache());
  ASSERT_TRUE(model::TraceIndex::open(file.string(), cache.string()).from_cache());
  const auto other = test_traces::scan_traces("scanC", 5, rng);
  write(other);
  age_forward();
  const auto ix = model::TraceIndex::open(file.string(), cache.string());
  EXPECT_FALSE(ix.from_cache());
  expect_matches(ix, other);
  // Same size, new content: the modification time alone tells it apart.
  auto same_size = other;
  same_size[1].answer_text = "bus <loc>";
  same_size[1].pred_class = "bus";
  write(same_size);
  age_forward();
  ASSERT_EQ(fs::file_size(file), model::traces_to_jsonl(other).size());
  const auto again = model::TraceIndex::open(file.string(), cache.string());
  EXPECT_FALSE(again.from_cache());
  EXPECT_EQ(again.summary(1).pred_class, std::optional<std::string>("bus"));
}

TEST_F(TraceIndexTest, DamagedCacheEntryIsIgnoredAndRewritten) {
  const auto traces = test_traces::mixed_set();
  write(traces);
  model::TraceIndex::open(file.string(), cache.string());
  const std::string entry = model::TraceIndex::cache_entry(cache.string(), file.string());
  const auto full = fs::file_size(entry);
  for (uintmax_t cut : {full / 2, full - 1, uintmax_t{3}}) {
    fs::resize_file(entry, cut);
    const auto ix = model::TraceIndex::open(file.string(), cache.string());
    EXPECT_FALSE(ix.from_cache()) << "cut at " << cut;
    expect_matches(ix, traces);
    EXPECT_EQ(fs::file_size(entry), full);
  }
  // Bytes changed in place (a float, a count): the checksum tells.
  for (uintmax_t at : {full - 200, full / 2}) {
    {
      std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(at));
      const std::string junk(8, '\xff');
      f.write(junk.data(), 8);
    }
    const auto ix = model::TraceIndex::open(file.string(), cache.string());
    EXPECT_FALSE(ix.from_cache()) << "bytes changed at " << at;
    expect_matches(ix, traces);
  }
}

TEST_F(TraceIndexTest, LoadRefusesAFileChangedSinceItWasOpened) {
  write(test_traces::mixed_set());
  const auto ix = model::TraceIndex::open(file.string(), "");
  std::ofstream(file, std::ios::app) << "\n";
  try {
    ix.load(0);
    FAIL() << "load of a changed file succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": changed since it was opened"), std::string::npos) << e.what();
  }
}

TEST_F(TraceIndexTest, AProblemInTheFileIsReportedAsTheWholeReadReportsIt) {
  const auto traces = test_traces::mixed_set();
  std::string text = model::traces_to_jsonl(traces);
  const size_t at = text.find("\"j_star\":");
  text.replace(at, 9, "\"j_star\":\"x\",\"y\":");
  std::ofstream(file, std::ios::binary) << text;
  std::string whole;
  try {
    model::read_traces_jsonl(file.string());
  } catch (const std::runtime_error& e) {
    whole = e.what();
  }
  ASSERT_FALSE(whole.empty());
  try {
    model::TraceIndex::open(file.string(), cache.string());
    FAIL() << "a bad file was indexed";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), whole);
  }
  EXPECT_FALSE(fs::exists(model::TraceIndex::cache_entry(cache.string(), file.string())));
}
