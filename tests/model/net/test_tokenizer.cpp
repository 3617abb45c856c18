// Tokenizer: the closed vocabulary, coordinate bins, unknown words reported by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "model/net/examples.h"
#include "model/net/serialization.h"
#include "model/net/tokenizer.h"

namespace {

TEST(Tokenizer, VocabularyLayout) {
  model::Tokenizer tok;
  EXPECT_EQ(tok.size(), 5 + 28 + 8 + 433);
  EXPECT_EQ(tok.word(tok.loc_id()), "<loc>");
  EXPECT_EQ(tok.word(tok.bin_id(0.0)), "0.00");
  EXPECT_EQ(tok.word(tok.bin_id(-54.0)), "-54.00");
  EXPECT_EQ(tok.word(tok.bin_id(54.0)), "54.00");
  EXPECT_EQ(tok.word(tok.bin_id(99.0)), "54.00");       // clamped
  EXPECT_EQ(tok.word(tok.bin_id(3.125)), "3.25");        // halves away from zero
  EXPECT_EQ(tok.word(tok.bin_id(-0.1)), "0.00");         // never -0.00
  EXPECT_DOUBLE_EQ(tok.bin_value(tok.bin_id(-10.5)), -10.5);
}

TEST(Tokenizer, TemplatesRoundTrip) {
  model::Tokenizer tok;
  for (std::string q : {"What is in front of the car at (3.25, -10.50)?",
                        "What is to the left of the object behind the construction_vehicle at (0.00, 54.00)?",
                        "Where is the closest pedestrian to the ego vehicle?",
                        "Can the ego vehicle change lanes to the right?", "What object is at (-1.75, 2.00)?"}) {
    auto r = tok.tokenize(q);
    EXPECT_TRUE(r.unknown.empty()) << q;
    std::string lower = q;  // the vocabulary is lower-case; decoding gives the lower-cased text back
    for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    EXPECT_EQ(tok.decode(r.ids), lower);
  }
  EXPECT_EQ(tok.decode(tok.encode("truck <loc>")), "truck <loc>");
}

TEST(Tokenizer, ReportsUnknownWordsByName) {
  model::Tokenizer tok;
  auto r = tok.tokenize("What is near the giraffe at (3.3, 1.00)?");
  ASSERT_EQ(r.unknown.size(), 3u);
  EXPECT_EQ(r.unknown[0], "near");
  EXPECT_EQ(r.unknown[1], "giraffe");
  EXPECT_EQ(r.unknown[2], "3.3");  // off the 0.25 m grid: not guessed
  try {
    tok.encode("Where is the closest tram?");
    FAIL() << "expected UnknownWordsError";
  } catch (const model::UnknownWordsError& e) {
    ASSERT_EQ(e.words().size(), 1u);
    EXPECT_EQ(e.words()[0], "tram");
    EXPECT_NE(std::string(e.what()).find("'tram'"), std::string::npos);
  }
  EXPECT_FALSE(tok.tokenize("What object is at (60.00, 0.00)?").unknown.empty());  // outside +-54 m
  EXPECT_FALSE(tok.tokenize("<bos> car").unknown.empty());                           // specials are not words
}

// The studio's live panel asks with coordinates copied from anywhere: they are snapped to the
// grid, each change named, and nothing else in the question moves.
TEST(Tokenizer, CoordinatesOffTheGridAreSnappedAndNamed) {
  model::Tokenizer tok;
  std::vector<std::string> changes;
  const std::string q = tok.snap_coordinates("What object is at (-7.11, 47.78)?", &changes);
  EXPECT_EQ(q, "What object is at (-7.00, 47.75)?");
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0], "-7.11 -> -7.00");
  EXPECT_EQ(changes[1], "47.78 -> 47.75");
  EXPECT_TRUE(tok.tokenize(q).unknown.empty());
  changes.clear();
  EXPECT_EQ(tok.snap_coordinates("What is to the left of the car at (3.25, 60.)?", &changes),
            "What is to the left of the car at (3.25, 54.00)?");
  ASSERT_EQ(changes.size(), 1u);  // 3.25 is on the grid and stays as typed
  EXPECT_EQ(changes[0], "60. -> 54.00");
  changes.clear();
  EXPECT_EQ(tok.snap_coordinates("Where is the closest car to the ego vehicle?", &changes),
            "Where is the closest car to the ego vehicle?");
  EXPECT_TRUE(changes.empty());
  EXPECT_EQ(tok.snap_coordinates("What object is at (0.1, -0.1).", nullptr), "What object is at (0.00, 0.00).");
}

TEST(Tokenizer, AQuestionWithoutWordsIsRefused) {
  model::Tokenizer tok;
  for (const char* q : {"", "   ", "\t\n", " ? . , ( ) "})
    EXPECT_THROW(model::prompt_ids(q, tok), std::invalid_argument) << "'" << q << "'";
  const std::string q = "Where is the closest pedestrian to the ego vehicle?";
  EXPECT_EQ(model::prompt_ids(q, tok).size(), 2u + tok.tokenize(q).ids.size());
}

TEST(Serialization, CurvesAreBijectiveAndLocal) {
  std::vector<std::array<int32_t, 3>> grid;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) grid.push_back({x, y, z});
  for (int o = 0; o < model::kNumCurveOrders; ++o) {
    auto codes = model::serialize_codes(grid, static_cast<model::CurveOrder>(o));
    std::vector<uint64_t> sorted = codes;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end()) << "order " << o;
    EXPECT_EQ(sorted.back(), 511u) << "codes of an 8^3 cube fill 0..511";
  }
  // Hilbert: consecutive cells along the curve are face neighbours.
  auto perm = model::serialize_order(grid, model::CurveOrder::hilbert);
  for (size_t i = 1; i < perm.size(); ++i) {
    const auto &a = grid[perm[i - 1]], &b = grid[perm[i]];
    int d = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
    EXPECT_EQ(d, 1) << "at " << i;
  }
  EXPECT_EQ(model::morton3(1, 0, 0), 1u);
  EXPECT_EQ(model::morton3(0, 1, 0), 2u);
  EXPECT_EQ(model::morton3(0, 0, 1), 4u);
  EXPECT_NE(model::curve_for_block(0), model::curve_for_block(1));
}

}  // namespace
