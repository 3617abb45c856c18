// load_dataset_cached: the second open reads the cache entry and gives what the tables give;
// any change to a table, a scan or the folders rebuilds it; a dataroot with problems is not cached.
#include <gtest/gtest.h>

#include <fstream>

#include "model/dataset.h"
#include "tests/model/io/fixture.h"

namespace {

using namespace test_io;

void expect_same(const model::Dataset& a, const model::Dataset& b) {
  EXPECT_EQ(a.dataroot, b.dataroot);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.problems, b.problems);
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  for (size_t i = 0; i < a.keyframes.size(); ++i) {
    const model::Scene &x = a.keyframes[i], &y = b.keyframes[i];
    EXPECT_EQ(x.dataset, y.dataset);
    EXPECT_EQ(x.sample_token, y.sample_token);
    EXPECT_EQ(x.scene_name, y.scene_name);
    EXPECT_EQ(x.split, y.split);
    EXPECT_EQ(x.timestamp, y.timestamp);
    EXPECT_EQ(x.lidar_path, y.lidar_path);
    EXPECT_EQ(x.scan_path, y.scan_path);
    EXPECT_EQ(x.lidarseg_path, y.lidarseg_path);
    ASSERT_EQ(x.boxes.size(), y.boxes.size());
    for (size_t k = 0; k < x.boxes.size(); ++k) {
      const model::Box &p = x.boxes[k], &q = y.boxes[k];
      EXPECT_EQ(p.cls, q.cls);
      EXPECT_EQ(p.category, q.category);
      EXPECT_EQ(p.token, q.token);
      EXPECT_EQ(p.instance_token, q.instance_token);
      EXPECT_EQ(p.num_lidar_pts, q.num_lidar_pts);
      // Bit for bit: the entry stores the doubles the loader computed.
      for (auto [u, v] : {std::pair{p.x, q.x}, {p.y, q.y}, {p.z, q.z}, {p.l, q.l}, {p.w, q.w}, {p.h, q.h},
                          {p.yaw, q.yaw}})
        EXPECT_EQ(u, v);
    }
  }
}

class DatasetCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fix = make_fixture(default_frames());
    root = dir.path() / "root";
    cache = (dir.path() / "cache").string();
    write_fixture(root, fix);
    opt.dataroot = root.string();
  }
  model::Dataset open(bool& from_cache) { return model::load_dataset_cached(opt, cache, &from_cache); }
  // Moves a file's modification time on, as an edit a moment later does.
  static void touch(const fs::path& p) { fs::last_write_time(p, fs::last_write_time(p) + std::chrono::seconds(2)); }
  TempDir dir;
  Fixture fix;
  fs::path root;
  std::string cache;
  model::LoadOptions opt;
};

}  // namespace

TEST_F(DatasetCacheTest, SecondOpenReadsTheEntryAndEqualsTheTables) {
  bool cached = true;
  const model::Dataset parsed = model::load_dataset(opt);
  ASSERT_TRUE(parsed.problems.empty());
  const model::Dataset first = open(cached);
  EXPECT_FALSE(cached);
  expect_same(first, parsed);
  const std::string entry = model::dataset_cache_entry(opt, cache);
  ASSERT_TRUE(fs::exists(entry));
  EXPECT_EQ(fs::path(entry).parent_path(), fs::path(cache));
  const model::Dataset second = open(cached);
  EXPECT_TRUE(cached);
  expect_same(second, parsed);
}

TEST_F(DatasetCacheTest, ChangedTableScanOrFolderRebuildsTheEntry) {
  bool cached = false;
  open(cached);
  open(cached);
  ASSERT_TRUE(cached);
  // A table edited in place: one box moved.
  fix.sample_annotation[0]["translation"][0] = fix.sample_annotation[0]["translation"][0].get<double>() + 1.0;
  write_json(root / fix.version / "sample_annotation.json", fix.sample_annotation);
  touch(root / fix.version / "sample_annotation.json");
  const model::Dataset after = open(cached);
  EXPECT_FALSE(cached);
  expect_same(after, model::load_dataset(opt));
  open(cached);
  ASSERT_TRUE(cached);
  // A scan replaced.
  touch(after.keyframes[1].scan_path);
  open(cached);
  EXPECT_FALSE(cached);
  open(cached);
  ASSERT_TRUE(cached);
  // A file added to the table folder (a lidarseg table would be one).
  std::ofstream(root / fix.version / "notes.txt") << "x";
  open(cached);
  EXPECT_FALSE(cached);
}

TEST_F(DatasetCacheTest, ADatarootWithProblemsIsParsedEveryTime) {
  fs::remove(fs::path(model::load_dataset(opt).keyframes[0].scan_path));  // that keyframe is skipped
  bool cached = true;
  const model::Dataset first = open(cached);
  EXPECT_FALSE(cached);
  ASSERT_FALSE(first.problems.empty());
  EXPECT_FALSE(fs::exists(model::dataset_cache_entry(opt, cache)));
  const model::Dataset second = open(cached);
  EXPECT_FALSE(cached);
  EXPECT_EQ(second.problems, first.problems);
}

TEST_F(DatasetCacheTest, DamagedEntryIsIgnoredAndNoCacheFolderCachesNothing) {
  bool cached = false;
  const model::Dataset parsed = open(cached);
  const std::string entry = model::dataset_cache_entry(opt, cache);
  fs::resize_file(entry, fs::file_size(entry) - 5);
  expect_same(open(cached), parsed);
  EXPECT_FALSE(cached);
  open(cached);
  EXPECT_TRUE(cached);
  const std::string none;
  expect_same(model::load_dataset_cached(opt, none, &cached), parsed);
  EXPECT_FALSE(cached);
}
