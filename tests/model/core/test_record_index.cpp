#include "model/record_index.h"

#include <gtest/gtest.h>

#include "model/trace.h"

namespace {

model::Box box_at(const std::string& token, double x, double y) {
  model::Box b;
  b.token = token;
  b.x = x;
  b.y = y;
  b.w = 2;
  b.l = 4;
  b.h = 1.5;
  return b;
}

model::Scene scene(const std::string& token, std::vector<model::Box> boxes) {
  model::Scene s;
  s.sample_token = token;
  s.boxes = std::move(boxes);
  return s;
}

model::QaRecord record(const std::string& id, const std::string& sample, model::QaObject target) {
  model::QaRecord r;
  r.id = id;
  r.sample_token = sample;
  r.target = std::move(target);
  return r;
}

TEST(FindBox, ByTokenFirstThenByCentre) {
  const model::Scene s = scene("s", {box_at("a", 1, 2), box_at("b", 5, 6), box_at("c", 1, 2)});
  EXPECT_EQ(model::find_box(s, "b"), &s.boxes[1]);
  EXPECT_EQ(model::find_box(s, "missing"), nullptr);
  EXPECT_EQ(model::find_box(s, ""), nullptr);  // an empty token names no box
  // A token wins over the centre; without a token (KITTI ids) the centre finds the first box there.
  EXPECT_EQ(model::find_box(s, model::QaObject{"car", {1, 2}, "c"}), &s.boxes[2]);
  EXPECT_EQ(model::find_box(s, model::QaObject{"car", {5, 6}, ""}), &s.boxes[1]);
  EXPECT_EQ(model::find_box(s, model::QaObject{"car", {5.0005, 6}, ""}), &s.boxes[1]);
  EXPECT_EQ(model::find_box(s, model::QaObject{"car", {5.01, 6}, ""}), nullptr);
  // An unknown token falls back to the centre.
  EXPECT_EQ(model::find_box(s, model::QaObject{"car", {5, 6}, "gone"}), &s.boxes[1]);
}

TEST(RecordIndex, FindsSceneRecordTraceAndTargetBox) {
  const std::vector<model::Scene> scenes{scene("s0", {box_at("a", 1, 2)}), scene("s1", {box_at("b", 3, 4)})};
  const std::vector<model::QaRecord> records{record("s1/loc/0", "s1", {"car", {3, 4}, "b"}),
                                             record("s0/loc/0", "s0", {"car", {9, 9}, ""}),
                                             record("gone/loc/0", "gone", {"car", {1, 2}, "a"})};
  std::vector<model::Trace> traces(3);
  traces[0].qa_id = "s0/loc/0";
  traces[1].qa_id = "s1/loc/0";
  traces[2].qa_id = "s0/loc/0";  // repeated: the first is the one found
  const model::RecordIndex ix(&scenes, &records, &traces);

  EXPECT_EQ(ix.scene_index("s1"), 1u);
  EXPECT_EQ(ix.scene("s0"), &scenes[0]);
  EXPECT_EQ(ix.scene("nope"), nullptr);
  EXPECT_EQ(ix.record_index("s0/loc/0"), 1u);
  EXPECT_EQ(ix.record("s1/loc/0"), &records[0]);
  EXPECT_EQ(ix.record("x"), nullptr);
  EXPECT_EQ(ix.trace("s0/loc/0"), &traces[0]);
  EXPECT_EQ(ix.trace("s1/loc/0"), &traces[1]);
  EXPECT_EQ(ix.trace("gone/loc/0"), nullptr);
  EXPECT_EQ(ix.scene_of(records[0]), &scenes[1]);
  EXPECT_EQ(ix.scene_of(records[2]), nullptr);
  EXPECT_EQ(ix.target_box(records[0]), &scenes[1].boxes[0]);
  EXPECT_EQ(ix.target_box(records[1]), nullptr);  // no token, no box at its centre
  EXPECT_EQ(ix.target_box(records[2]), nullptr);  // its keyframe is not loaded
}

TEST(RecordIndex, WithoutTracesFindsNoTraceAndDefaultIsEmpty) {
  const std::vector<model::Scene> scenes{scene("s0", {})};
  const std::vector<model::QaRecord> records;
  const model::RecordIndex ix(&scenes, &records);
  EXPECT_EQ(ix.trace("s0/loc/0"), nullptr);
  EXPECT_EQ(ix.scene("s0"), &scenes[0]);
  const model::RecordIndex empty;
  EXPECT_EQ(empty.scene("s0"), nullptr);
  EXPECT_EQ(empty.record("a"), nullptr);
  EXPECT_EQ(empty.trace("a"), nullptr);
}

}  // namespace
