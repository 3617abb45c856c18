#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "model/trace.h"
#include "tests/model/core/trace_samples.h"

namespace {

using test_traces::mixed_set;
using test_traces::scan_traces;
using test_traces::small_trace;

std::string error_of(const std::string& text) {
  try {
    model::read_traces_text(text, "t.jsonl");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(Trace, RoundTrip) {
  auto t = small_trace();
  auto back = model::trace_from_json_line(model::trace_to_json_line(t), "mem");
  EXPECT_EQ(back.qa_id, t.qa_id);
  EXPECT_FALSE(back.pred_class.has_value());
  ASSERT_TRUE(back.pred_xy.has_value());
  EXPECT_FLOAT_EQ((*back.pred_xy)[1], 2.5f);
  ASSERT_EQ(back.proposals.size(), 2u);
  EXPECT_FLOAT_EQ(back.proposals[0].alpha, 0.9f);
  EXPECT_EQ(back.proposals[0].members, 2);
  EXPECT_EQ(back.beta_index, t.beta_index);
  EXPECT_DOUBLE_EQ(back.lm_ms, 3.5);
  EXPECT_TRUE(back == t);
}

// The seed gate is written only when it is on; a record without it reads the paper's rule.
TEST(Trace, SeedGateRoundTripsAndIsAbsentWhenOff) {
  auto t = small_trace();
  t.prl = model::PrlParams{2.5f, 2.0f, 96, 0.7f};
  const std::string line = model::trace_to_json_line(t);
  EXPECT_NE(line.find("\"seed_min_fg\":0.7"), std::string::npos) << line;
  auto back = model::trace_from_json_line(line, "mem");
  ASSERT_TRUE(back.prl);
  EXPECT_FLOAT_EQ(back.prl->seed_min_fg, 0.7f);
  EXPECT_TRUE(back == t);
  t.prl->seed_min_fg = 0;
  EXPECT_EQ(model::trace_to_json_line(t).find("seed_min_fg"), std::string::npos);
  std::string bad = line;
  bad.replace(bad.find("0.7"), 3, "1.5");
  EXPECT_THROW(model::trace_from_json_line(bad, "mem"), std::exception);
  // The objectness gate likewise: written when on, false when absent, refused unless a bool.
  t.prl->seed_objectness = true;
  const std::string obj = model::trace_to_json_line(t);
  EXPECT_NE(obj.find("\"seed_objectness\":true"), std::string::npos) << obj;
  back = model::trace_from_json_line(obj, "mem");
  ASSERT_TRUE(back.prl);
  EXPECT_TRUE(back.prl->seed_objectness);
  EXPECT_TRUE(back == t);
  back.prl->seed_objectness = false;
  EXPECT_FALSE(back == t);
  t.prl->seed_objectness = false;
  EXPECT_EQ(model::trace_to_json_line(t).find("seed_objectness"), std::string::npos);
  std::string not_bool = obj;
  not_bool.replace(not_bool.find("true"), 4, "1");
  try {
    model::trace_from_json_line(not_bool, "mem");
    ADD_FAILURE() << "a number for seed_objectness was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("prl.seed_objectness"), std::string::npos) << e.what();
  }
}

TEST(Trace, InconsistentRecordsAreRefused) {
  auto t = small_trace();
  t.token_a.pop_back();
  EXPECT_THROW(model::trace_from_json_line(model::trace_to_json_line(t), "x"), std::runtime_error);
  t = small_trace();
  t.beta_index = {0, 7};
  EXPECT_THROW(model::trace_from_json_line(model::trace_to_json_line(t), "x"), std::runtime_error);
  t = small_trace();
  t.j_star = 5;
  EXPECT_THROW(model::trace_from_json_line(model::trace_to_json_line(t), "x"), std::runtime_error);
}

TEST(Trace, ScanBlocksExpandLosslesslyIntoPerQuestionRecords) {
  const auto traces = mixed_set();
  const std::string blocks = model::traces_to_jsonl(traces, model::TraceLayout::scan_blocks);
  const std::string flat = model::traces_to_jsonl(traces, model::TraceLayout::per_question);
  // One block per scan, the tokens written once per scan, the self-contained record apart.
  EXPECT_EQ(count(blocks, "\"kind\":\"scan\""), 2u);
  EXPECT_EQ(count(blocks, "\"tokens\""), 3u);
  EXPECT_EQ(count(flat, "\"tokens\""), traces.size());
  EXPECT_LT(blocks.size() * 2, flat.size());

  const auto from_blocks = model::read_traces_text(blocks, "blocks.jsonl");
  const auto from_flat = model::read_traces_text(flat, "flat.jsonl");
  ASSERT_EQ(from_blocks.size(), traces.size());
  ASSERT_EQ(from_flat.size(), traces.size());
  for (size_t i = 0; i < traces.size(); ++i) {
    EXPECT_TRUE(from_blocks[i] == traces[i]) << "record " << i << " (scan blocks)";
    EXPECT_TRUE(from_flat[i] == traces[i]) << "record " << i << " (per question)";
  }
  // Expanding the block file gives the per-question file byte for byte, and back.
  EXPECT_EQ(model::traces_to_jsonl(from_blocks, model::TraceLayout::per_question), flat);
  EXPECT_EQ(model::traces_to_jsonl(from_flat, model::TraceLayout::scan_blocks), blocks);
  // The hops and PRL parameters survive both forms.
  ASSERT_EQ(from_blocks[2].hops.size(), 2u);
  EXPECT_EQ(from_blocks[2].hops[0].role, "reference");
  EXPECT_FALSE(from_blocks[2].hops[1].p_hat.has_value());
  ASSERT_TRUE(from_blocks[0].prl.has_value());
  EXPECT_EQ(from_blocks[0].prl->M, 8);
}

TEST(Trace, StreamedWriterWritesWhatTheInMemoryOneHolds) {
  const auto traces = mixed_set();
  const std::string path = ::testing::TempDir() + "sl_trace_stream.jsonl";
  model::TraceWriter w(path, {});
  for (const auto& t : traces) w.add(t);
  w.commit();
  const auto back = model::read_traces_jsonl(path);
  ASSERT_EQ(back.size(), traces.size());
  EXPECT_EQ(model::traces_to_jsonl(back), model::traces_to_jsonl(traces));
  std::remove(path.c_str());
}

TEST(Trace, ScanComingBackWithOtherTokensGetsItsOwnBlock) {
  std::mt19937 rng(3);
  auto a = scan_traces("s", 2, rng);
  auto b = scan_traces("s", 2, rng);  // same token, another model's tokens
  a.insert(a.end(), b.begin(), b.end());
  const std::string text = model::traces_to_jsonl(a);
  EXPECT_EQ(count(text, "\"kind\":\"scan\""), 2u);
  EXPECT_NE(text.find("\"id\":\"s#2\""), std::string::npos);
  const auto back = model::read_traces_text(text, "x");
  ASSERT_EQ(back.size(), 4u);
  EXPECT_TRUE(back[3] == a[3]);
  EXPECT_EQ(back[3].sample_token, "s");
}

TEST(Trace, FloatsPrintAsShortestFloat32RoundTrip) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<uint32_t> bits;
  model::Trace t = small_trace();
  t.token_c.clear();
  t.token_a.clear();
  while (t.token_a.size() < 20000) {
    const uint32_t b = bits(rng);
    float f;
    std::memcpy(&f, &b, 4);
    if (!std::isfinite(f)) continue;
    t.token_a.push_back(f);
    t.token_c.push_back({std::fmod(f, 1e4f), 0.1f});
  }
  t.beta_index = {0, 1};
  const std::string line = model::trace_to_json_line(t);
  const auto back = model::trace_from_json_line(line, "mem");
  ASSERT_EQ(back.token_a.size(), t.token_a.size());
  for (size_t i = 0; i < t.token_a.size(); ++i) {
    ASSERT_EQ(std::memcmp(&back.token_a[i], &t.token_a[i], 4), 0) << t.token_a[i];
    ASSERT_EQ(back.token_c[i][0], t.token_c[i][0]);
  }
  EXPECT_NE(line.find("\"p\":[1.2,1.1],\"s\":3,\"alpha\":0.9,"), std::string::npos) << "short decimals stay short";
  EXPECT_EQ(line.find("0.10000000"), std::string::npos);
}

TEST(Trace, Format1RecordsReadAsBefore) {
  const std::string v1 =
      R"({"qa_id":"q1","model":"m","variant":"prl","answer_text":"<loc>","pred_class":null,"pred_xy":[1.0,2.0],)"
      R"("tokens":{"c":[[0.0,0.0],[1.0,1.0]],"a":[0.5,0.25]},)"
      R"("proposals":[{"o":[0.0,0.0],"p":[0.5,0.5],"s":1.5,"alpha":1.0,"members":2}],)"
      R"("j_star":0,"p_coarse":[0.5,0.5],"beta":{"index":[0,1],"beta":[0.5,0.5]},"fallback":false,)"
      R"("timing_ms":{"encoder":1.0,"lm":2.0,"prl":0.5}})";
  const auto t = model::read_traces_text(v1 + "\n", "v1.jsonl");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].qa_id, "q1");
  EXPECT_FALSE(t[0].prl.has_value());
  EXPECT_TRUE(t[0].hops.empty());
  EXPECT_TRUE(t[0].sample_token.empty());
  EXPECT_EQ(t[0].proposals[0].members, 2);
  EXPECT_DOUBLE_EQ(t[0].prl_ms, 0.5);
}

TEST(Trace, ErrorsNameFileLineAndField) {
  const std::string good = model::trace_to_json_line(small_trace());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return "\n" + s + "\n";  // on line 2
  };
  EXPECT_EQ(error_of(with("\"format\":2", "\"format\":3")).rfind("t.jsonl:2: format: ", 0), 0u);
  EXPECT_NE(error_of(with("\"format\":2", "\"format\":3")).find("this is format 3"), std::string::npos);
  EXPECT_EQ(error_of(with("\"a\":[0.1,", "\"a\":[null,")), "t.jsonl:2: tokens.a[0]: a finite number, got null");
  EXPECT_EQ(error_of(with("\"a\":[0.1,", "\"a\":[NaN,")), "t.jsonl:2: tokens.a[0]: a finite number, got NaN");
  EXPECT_EQ(error_of(with("\"s\":3,", "\"s\":-Infinity,")), "t.jsonl:2: proposals[0].s: a finite number, got -Infinity");
  EXPECT_EQ(error_of(with("\"qa_id\":\"tok/localization/0\"", "\"qa_id\":\"NaN\"")), "");  // in a string: text
  EXPECT_EQ(error_of(with("\"index\":[0,1]", "\"index\":[0,3]")),
            "t.jsonl:2: beta.index[1]: an integer in [0, 2], got 3");
  EXPECT_EQ(error_of(with("\"beta\":[0.25,0.75]", "\"beta\":[0.25]")),
            "t.jsonl:2: beta.beta: as many entries as beta.index (2), got 1");
  EXPECT_EQ(error_of(with("\"model\":\"ckpt\",", "")), "t.jsonl:2: model: present (a required field)");
  EXPECT_EQ(error_of(with("\"j_star\":0", "\"j_star\":\"0\"")), "t.jsonl:2: j_star: an integer, got a string");
  EXPECT_EQ(error_of(with("\"alpha\":0.9", "\"alpha\":1.5")),
            "t.jsonl:2: proposals[0].alpha: a number in [0, 1], got 1.5");
  EXPECT_EQ(error_of(with("\"members\":2", "\"members\":9")),
            "t.jsonl:2: proposals[0].members: an integer in [0, 3], got 9");
  EXPECT_EQ(error_of(with("\"pred_xy\":[1.5,2.5]", "\"pred_xy\":[1.5]")),
            "t.jsonl:2: pred_xy: [x, y] in metres, got 1 values");
  EXPECT_EQ(error_of("{\"format\":2,\"qa_id\":\"x\" \n").rfind("t.jsonl:1: record: valid JSON (", 0), 0u);
}

TEST(Trace, EveryProblemOfAFileIsListed) {
  std::mt19937 rng(5);
  const std::string blocks = model::traces_to_jsonl(scan_traces("S", 3, rng));
  std::string bad = blocks;
  // Break the second question's scores and refer the third to a block that does not exist.
  const size_t q2 = bad.find("\"scores\":{\"s\":[");
  bad.replace(q2, 15, "\"scores\":{\"s\":[1e999,");
  const size_t last = bad.rfind("\"scan\":\"S\"");
  bad.replace(last, 10, "\"scan\":\"T\"");
  const auto r = model::check_traces_text(bad, "b.jsonl");
  ASSERT_EQ(r.problems.size(), 2u);
  EXPECT_EQ(r.problems[0].where, "b.jsonl:3");
  EXPECT_EQ(r.problems[0].field, "record");  // 1e999 is not a JSON number nlohmann accepts
  EXPECT_EQ(r.problems[1].where, "b.jsonl:4");
  EXPECT_EQ(r.problems[1].field, "scan");
  EXPECT_EQ(r.traces.size(), 1u);
  // A broken array reports its first entries, then a count of the rest.
  std::string nan_tokens = blocks;
  for (int k = 0; k < 6; ++k) nan_tokens.replace(nan_tokens.find("\"a\":[") + 5, 0, "null,");
  const auto r2 = model::check_traces_text(nan_tokens, "n.jsonl");
  // 3 entries, the count, the length against c, and each of the 3 questions' block reference.
  ASSERT_EQ(r2.problems.size(), 8u);
  EXPECT_EQ(r2.problems[0].message(), "n.jsonl:1: tokens.a[0]: a finite number, got null");
  EXPECT_EQ(r2.problems[3].message(), "n.jsonl:1: tokens.a: 3 more entries with problems like the ones above");
  EXPECT_EQ(r2.problems[4].field, "tokens.a");
  EXPECT_EQ(r2.problems[5].message(), "n.jsonl:2: scan: a valid scan block, block 'S' (line 1) has problems");
}
