// The studio's UI-independent pieces: view transform, layout, arguments, recent files,
// frame statistics, point colouring ranges, hover picking.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/cli/args.h"
#include "app/studio/bev_view.h"
#include "viz/bev_layers.h"
#include "app/studio/file_browser.h"
#include "app/studio/frame_timer.h"
#include "app/studio/point_colouring.h"
#include "app/studio/recent_files.h"
#include "app/studio/studio_args.h"
#include "app/studio/studio_data.h"
#include "app/studio/app_state.h"
#include "app/studio/studio_actions.h"
#include "app/studio/ui_layout.h"

namespace fs = std::filesystem;
using namespace app;

TEST(BevView, WorldScreenRoundTripAndAxes) {
  BevView v;
  v.rect = {100, 50, 400, 300};
  v.cx = 2;
  v.cy = -3;
  v.scale = 10;
  auto c = v.to_screen(2, -3);
  EXPECT_FLOAT_EQ(c[0], 300);  // centre of the rect
  EXPECT_FLOAT_EQ(c[1], 200);
  auto fwd = v.to_screen(2, -2);  // +y forward is up on screen
  EXPECT_FLOAT_EQ(fwd[1], 190);
  auto right = v.to_screen(3, -3);
  EXPECT_FLOAT_EQ(right[0], 310);
  auto w = v.to_world(137.5f, 81.25f);
  auto back = v.to_screen(w[0], w[1]);
  EXPECT_NEAR(back[0], 137.5f, 1e-3);
  EXPECT_NEAR(back[1], 81.25f, 1e-3);
}

TEST(BevView, ZoomKeepsPointUnderCursor) {
  BevView v;
  v.rect = {0, 0, 800, 600};
  v.scale = 5;
  const auto before = v.to_world(620, 130);
  zoom_at(v, 620, 130, 2.5);
  EXPECT_DOUBLE_EQ(v.scale, 12.5);
  const auto after = v.to_world(620, 130);
  EXPECT_NEAR(after[0], before[0], 1e-9);
  EXPECT_NEAR(after[1], before[1], 1e-9);
  zoom_at(v, 0, 0, 1e9);
  EXPECT_DOUBLE_EQ(v.scale, 400.0);  // clamped
}

TEST(BevView, PanFollowsTheDrag) {
  BevView v;
  v.rect = {0, 0, 100, 100};
  v.scale = 10;
  const auto under = v.to_world(50, 50);
  v.pan_pixels(20, -10);  // drag right and up: the world point moves with the cursor
  const auto s = v.to_screen(under[0], under[1]);
  EXPECT_NEAR(s[0], 70, 1e-4);
  EXPECT_NEAR(s[1], 40, 1e-4);
}

TEST(BevView, FitShowsTheWholeExtent) {
  BevView v;
  v.rect = {0, 0, 400, 200};
  fit_extent(v, -50, 50, -10, 30, 0.05);
  for (double x : {-50.0, 50.0})
    for (double y : {-10.0, 30.0}) {
      const auto s = v.to_screen(x, y);
      EXPECT_GE(s[0], -0.01f);
      EXPECT_LE(s[0], 400.01f);
      EXPECT_GE(s[1], -0.01f);
      EXPECT_LE(s[1], 200.01f);
    }
  EXPECT_NEAR(v.scale, 400 * 0.9 / 100, 1e-9);  // width-bound
}

TEST(UiLayout, PanelsTileTheWindowWithoutOverlap) {
  for (Layout l : {Layout::triage, Layout::live, Layout::annotate}) {
    const UiLayout u = compute_layout(l, 1280, 800);
    EXPECT_FLOAT_EQ(u.left.x, 0);
    EXPECT_FLOAT_EQ(u.left.x + u.left.w, u.canvas.x);
    EXPECT_FLOAT_EQ(u.canvas.x + u.canvas.w, u.right.x);
    EXPECT_FLOAT_EQ(u.right.x + u.right.w, 1280);
    EXPECT_FLOAT_EQ(u.canvas.y, kToolbarHeight);
    EXPECT_FLOAT_EQ(u.canvas.y + u.canvas.h, 800);
    EXPECT_GT(u.canvas.w, 300);
  }
  // Deterministic: the same inputs give the same rectangles (scripted clicks rely on it).
  const UiLayout a = compute_layout(Layout::triage, 1280, 800), b = compute_layout(Layout::triage, 1280, 800);
  EXPECT_EQ(a.canvas.x, b.canvas.x);
  EXPECT_EQ(a.right.w, b.right.w);
}

namespace {
StudioArgs parse(std::vector<std::string> v) {
  v.insert(v.begin(), "spatiallidar-studio");
  std::vector<char*> argv;
  for (auto& s : v) argv.push_back(s.data());
  return parse_studio_args(static_cast<int>(argv.size()), argv.data());
}
}  // namespace

TEST(StudioArgs, ParsesEveryFlag) {
  const StudioArgs a = parse({"--dataroot", "/d", "--qa", "q.jsonl", "--traces", "t.jsonl", "--traces-b", "t2.jsonl",
                              "--checkpoint-b", "b.ckpt", "--screenshot", "o.png",
                              "--select", "tok/localization/0", "--layout", "annotate", "--size", "1024x640",
                              "--bench-frames", "50", "--bench-sweeps", "10", "--live", "--ask", "Where is the car?",
                              "--redraw", "full", "--layers", "points,n_ref,hops", "--no-cache"});
  EXPECT_EQ(a.dataroot, "/d");
  EXPECT_EQ(a.qa, "q.jsonl");
  EXPECT_EQ(a.traces[0], "t.jsonl");
  EXPECT_EQ(a.traces[1], "t2.jsonl");  // side B
  EXPECT_EQ(a.checkpoint[0], "");
  EXPECT_EQ(a.checkpoint[1], "b.ckpt");
  EXPECT_EQ(a.screenshot, "o.png");
  EXPECT_EQ(a.select, "tok/localization/0");
  EXPECT_EQ(a.layout, Layout::annotate);
  EXPECT_EQ(a.width, 1024);
  EXPECT_EQ(a.height, 640);
  EXPECT_EQ(a.bench_frames, 50);
  EXPECT_EQ(a.bench_sweeps, 10);
  EXPECT_TRUE(a.live);
  EXPECT_EQ(a.ask, "Where is the car?");
  EXPECT_EQ(a.redraw, "full");
  EXPECT_EQ(a.layers, "points,n_ref,hops");
  EXPECT_TRUE(a.no_cache);
  EXPECT_FALSE(parse({}).live);
  EXPECT_FALSE(parse({}).no_cache);
  EXPECT_EQ(parse({}).redraw, "auto");
  EXPECT_TRUE(parse({"--help"}).help);
}

TEST(StudioArgs, RejectsBadInput) {
  EXPECT_THROW(parse({"--layout", "grid"}), UsageError);
  EXPECT_THROW(parse({"--size", "big"}), UsageError);
  EXPECT_THROW(parse({"--size", "10x10"}), UsageError);
  EXPECT_THROW(parse({"--frobnicate", "1"}), UsageError);
  EXPECT_THROW(parse({"stray"}), UsageError);
  EXPECT_THROW(parse({"--bench-sweeps", "0"}), UsageError);
  EXPECT_THROW(parse({"--redraw", "sometimes"}), UsageError);
  EXPECT_THROW(parse({"--ask", ""}), UsageError);
  EXPECT_THROW(parse({"--layers", "points,lasers"}), UsageError);
  EXPECT_THROW(parse({"--layers", ""}), UsageError);
  EXPECT_THROW(parse({"--colour", "rainbow"}), UsageError);
  EXPECT_THROW(parse({"--backend-timeout", "0"}), UsageError);
  EXPECT_THROW(parse({"--frames", "-1"}), UsageError);
}

namespace {
std::string studio_error(std::vector<std::string> v) {
  try {
    parse(std::move(v));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StudioArgs, RangesNameTheFlag) {
  EXPECT_EQ(studio_error({"--bench-sweeps", "0"}), "--bench-sweeps: expected an integer in 1..50, got '0'");
  EXPECT_EQ(studio_error({"--backend-timeout", "0"}), "--backend-timeout: expected a number in (0, 86400], got '0'");
  EXPECT_EQ(studio_error({"--backend-timeout", "86400"}), "");
  EXPECT_EQ(studio_error({"--layout", "grid"}), "--layout: expected triage, live or annotate, got 'grid'");
  EXPECT_EQ(studio_error({"--frobnicate", "1"}), "unknown option --frobnicate");
  EXPECT_EQ(studio_error({"stray"}), "unexpected argument 'stray'");
}

// --dataroot, --qa, --checkpoint and --traces are the CLI's definitions: the same value is
// refused with the same words by the studio and by a command.
TEST(StudioArgs, SharedFlagsAreTheCliDefinitions) {
  for (const OptionDef& d : {opt::dataroot, opt::qa, opt::checkpoint, opt::traces}) {
    for (std::vector<std::string> v : {std::vector<std::string>{"--" + d.name, ""},
                                        std::vector<std::string>{"--" + d.name}}) {
      std::string cli_error;
      std::vector<char*> argv;
      for (auto& s : v) argv.push_back(s.data());
      try {
        Args(static_cast<int>(argv.size()), argv.data(), "usage: cmd\n", {d});
      } catch (const UsageError& e) {
        cli_error = e.what();
      }
      EXPECT_FALSE(cli_error.empty()) << d.name;
      EXPECT_EQ(studio_error(v), cli_error) << d.name;
    }
  }
  const StudioArgs help = parse({"--help"});
  for (const char* flag : {"--dataroot DIR", "--qa FILE", "--checkpoint FILE", "--traces-b FILE", "--bench-sweeps K",
                           "--no-cache", "an integer in 1..50"})
    EXPECT_NE(help.usage.find(flag), std::string::npos) << flag;
}

TEST(RecentFiles, TouchOrdersDeduplicatesAndTrims) {
  RecentFiles r;
  for (int i = 0; i < 12; ++i) r.touch(RecentKind::qa, "q" + std::to_string(i));
  r.touch(RecentKind::qa, "q5");
  ASSERT_EQ(r.of(RecentKind::qa).size(), RecentFiles::kMaxPerKind);
  EXPECT_EQ(r.of(RecentKind::qa)[0], "q5");
  EXPECT_EQ(r.of(RecentKind::qa)[1], "q11");
  EXPECT_EQ(std::count(r.of(RecentKind::qa).begin(), r.of(RecentKind::qa).end(), "q5"), 1);
  EXPECT_TRUE(r.of(RecentKind::dataroot).empty());
}

TEST(RecentFiles, PersistsUnderXdgConfigHome) {
  const fs::path dir = fs::temp_directory_path() / ("sl_recent_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  const std::string path = recent_files_path();
  EXPECT_EQ(path, (dir / "spatiallidar-studio" / "recent.json").string());
  RecentFiles r;
  r.touch(RecentKind::dataroot, "/data/sim");
  r.touch(RecentKind::checkpoint, "/m/a.ckpt");
  save_recent_files(path, r);
  const RecentFiles back = load_recent_files(path);
  EXPECT_EQ(back.of(RecentKind::dataroot), std::vector<std::string>{"/data/sim"});
  EXPECT_EQ(back.of(RecentKind::checkpoint), std::vector<std::string>{"/m/a.ckpt"});
  { std::ofstream(path) << "{ not json"; }
  std::string warning;
  const RecentFiles bad = load_recent_files(path, &warning);
  EXPECT_TRUE(bad.of(RecentKind::dataroot).empty());
  EXPECT_NE(warning.find(path), std::string::npos);
  ::unsetenv("XDG_CONFIG_HOME");
  fs::remove_all(dir);
}

TEST(FrameTimer, MedianAndPercentile) {
  const FrameTimes t = summarize_frame_times({5, 1, 3, 2, 4, 100, 6, 7, 8, 9});
  EXPECT_DOUBLE_EQ(t.median, 5.5);
  EXPECT_DOUBLE_EQ(t.max, 100);
  EXPECT_DOUBLE_EQ(t.p90, 100);
  EXPECT_EQ(t.frames, 10);
  EXPECT_EQ(summarize_frame_times({}).frames, 0);
}

TEST(PointColouring, PerSampleRangeIgnoresOutliers) {
  std::vector<model::LidarPoint> pts;
  for (int i = 0; i < 1000; ++i) pts.push_back({0, 0, static_cast<float>(i % 100) * 0.01f, 10.f, 0});
  pts[0].z = 500;  // one wild return
  const viz::ScalarRange r = viz::scan_range(pts, viz::PointColoring::height);
  EXPECT_LT(r.hi, 1.01f);
  EXPECT_GE(r.lo, 0.0f);
  const viz::ScalarRange shared = shared_range(viz::PointColoring::height);
  EXPECT_LT(shared.lo, shared.hi);
}

TEST(StudioData, AggregatedSweepsMultiplyThePoints) {
  model::Scene s;
  for (int i = 0; i < 100; ++i) s.points.push_back({static_cast<float>(i), 1.f, 0.f, 1.f, 0.f});
  aggregate_sweeps(s, 10);
  EXPECT_EQ(s.points.size(), 1000u);
  EXPECT_FLOAT_EQ(s.points[0].x, 0.f);
  EXPECT_NE(s.points[150].x, s.points[50].x);  // rotated copies, not duplicates
}

// A QA file from another dataroot is named in words: how many records match, and where the
// others come from.
TEST(StudioData, DatarootMismatchSaysHowManyMatchAndWhereTheOthersAreFrom) {
  StudioData d;
  EXPECT_EQ(dataroot_mismatch(d), "");  // nothing open
  d.dataset = model::Dataset{};
  d.dataroot = "/data/sim";
  model::Scene k;
  k.sample_token = "tok0";
  d.dataset->keyframes.push_back(k);
  model::QaRecord a;
  a.sample_token = "tok0";
  a.split = "train";
  a.dataset = "sim";
  d.records = {a};
  d.reindex();
  EXPECT_EQ(dataroot_mismatch(d), "");  // every record matches
  model::QaRecord b = a;
  b.sample_token = "real0";
  b.split = "mini_train";
  b.dataset = "nuscenes";
  d.records.push_back(b);
  d.records.push_back(b);
  EXPECT_EQ(dataroot_mismatch(d),
            "1 of 3 records match this dataroot (/data/sim, 1 keyframes); the others are from split mini_train "
            "(dataset nuscenes)");
}

// Two models on the same records: the comparison filter, B's rows and the B - A histogram.
TEST(StudioTriage, ComparingFiltersByWhichSideIsRightAndBinsTheDifference) {
  AppState s;
  auto record = [](const std::string& id, float x, float y) {
    model::QaRecord r;
    r.id = id;
    r.sample_token = "tok";
    r.task = model::Task::localization;
    r.question = "Where is the closest car to the ego vehicle?";
    r.answer = "<loc>";
    r.target = model::QaObject{"car", {x, y}, "ann-" + id};
    return r;
  };
  auto trace = [](const std::string& id, float x, float y) {
    model::Trace t;
    t.qa_id = id;
    t.answer_text = "<loc>";
    t.pred_xy = model::Vec2f{x, y};
    return t;
  };
  s.data.records = {record("r0", 0, 10), record("r1", 5, 5), record("r2", -3, 0)};
  // A: right, wrong (3 m), wrong (1 m). B: wrong (2 m), right, no answer.
  s.sides[0].traces = traces_from({trace("r0", 0, 10.2f), trace("r1", 5, 8), trace("r2", -3, 1)}, "a");
  s.sides[1].traces = traces_from({trace("r0", 0, 12), trace("r1", 5, 5.1f)}, "b");
  s.live.compare = true;
  refresh_triage(s);
  auto& t = s.triage;
  EXPECT_EQ(t.a_right_b_wrong, 1);
  EXPECT_EQ(t.a_wrong_b_right, 1);
  ASSERT_EQ(t.differences.size(), 3u);
  EXPECT_NEAR(*t.differences[0], 1.8, 1e-4);
  EXPECT_NEAR(*t.differences[1], -2.9, 1e-4);
  EXPECT_FALSE(t.differences[2]);
  EXPECT_EQ(t.difference.missing, 1);
  t.filter.comparison = model::Comparison::a_wrong_b_right;
  apply_triage_filter(s);
  EXPECT_EQ(t.view, (std::vector<int>{1}));
  EXPECT_EQ(t.a_wrong_b_right, 1) << "the counts are over the rows the other filters keep";
  t.filter.comparison = model::Comparison::any;
  t.sort = {model::TriageColumn::error_diff, true};
  apply_triage_filter(s);
  EXPECT_EQ(t.view, (std::vector<int>{1, 0, 2}));
  // Not comparing: the comparison filter and B's columns have no effect.
  t.filter.comparison = model::Comparison::a_right_b_wrong;
  s.live.compare = false;
  apply_triage_filter(s);
  EXPECT_EQ(t.view, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t.a_right_b_wrong, 0);
}

// A traces file: the triage rows come from the summaries, the record panel's trace is read when
// drawn, and a file changed behind the studio's back is named instead of drawn.
TEST(StudioTraces, FileBackedSetReadsTracesOnDemandAndNamesAChangedFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sl_studio_traces";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<model::Trace> traces;
  for (int i = 0; i < 12; ++i) {
    model::Trace t;
    t.qa_id = "q" + std::to_string(i);
    t.sample_token = "scan" + std::to_string(i / 4);
    t.answer_text = "<loc>";
    t.pred_xy = model::Vec2f{float(i), 1};
    t.token_c = {{0, 0}, {float(i), 2}};
    t.token_a = {-1.0f - i, 3.0f};
    t.proposals = {{{0, 0}, {float(i), 1}, 2, 1, 2}};
    t.j_star = 0;
    t.beta_index = {0, 1};
    t.beta = {0.5f, 0.5f};
    traces.push_back(t);
  }
  const std::string path = (dir / "t.jsonl").string(), cache = (dir / "cache").string();
  model::write_traces_jsonl(path, traces);
  for (int pass = 0; pass < 2; ++pass) {  // parsed, then from the cache
    TraceSet set;
    open_traces(set, path, cache);
    EXPECT_EQ(set.from_cache(), pass == 1);
    ASSERT_EQ(set.size(), traces.size());
    EXPECT_FLOAT_EQ(set.a_range.lo, -12);
    EXPECT_FLOAT_EQ(set.a_range.hi, 3);
    for (const auto& t : traces) {
      const model::Trace* sum = set.summary(t.qa_id);
      ASSERT_NE(sum, nullptr);
      EXPECT_TRUE(sum->token_c.empty());
      EXPECT_EQ(sum->pred_xy, t.pred_xy);
      const model::Trace* full = set.find(t.qa_id);
      ASSERT_NE(full, nullptr);
      EXPECT_TRUE(*full == t);
    }
    EXPECT_EQ(set.find("nope"), nullptr);
  }
  TraceSet set;
  open_traces(set, path, cache);
  const model::Trace* kept = set.find("q0");  // loaded before the change: still drawn
  ASSERT_NE(kept, nullptr);
  std::ofstream(path, std::ios::app) << "\n";
  EXPECT_EQ(set.find("q5"), nullptr);
  EXPECT_NE(set.load_error("q5").find("changed since it was opened"), std::string::npos) << set.load_error("q5");
  EXPECT_EQ(set.find("q0"), kept);
  EXPECT_EQ(set.load_error("q0"), "");
  fs::remove_all(dir);
}

// The Open panel's browser lists folders first, then the files the field takes; hidden entries
// are left out and an unreadable folder is named, not thrown.
TEST(FileBrowser, ListsFoldersThenMatchingFilesAndNamesAMissingFolder) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sl_browse";
  fs::remove_all(dir);
  fs::create_directories(dir / "zeta");
  fs::create_directories(dir / "alpha");
  fs::create_directories(dir / ".hidden");
  for (const char* f : {"b.jsonl", "a.jsonl", "notes.txt", ".secret.jsonl", "m.ckpt"}) std::ofstream(dir / f) << "x";
  const FolderListing l = list_folder(dir.string(), {".jsonl"});
  EXPECT_EQ(l.error, "");
  EXPECT_EQ(l.folder, dir.lexically_normal().string());
  std::vector<std::string> names;
  for (const auto& e : l.entries) names.push_back(e.name + (e.is_folder ? "/" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"alpha/", "zeta/", "a.jsonl", "b.jsonl"}));
  EXPECT_EQ(l.entries[2].bytes, 1u);
  EXPECT_EQ(list_folder(dir.string(), {}, false).entries.size(), 2u) << "folders only";
  EXPECT_EQ(list_folder(dir.string(), {}).entries.size(), 6u) << "every visible file";
  const FolderListing missing = list_folder((dir / "nope").string(), {});
  EXPECT_TRUE(missing.entries.empty());
  EXPECT_NE(missing.error.find("nope"), std::string::npos) << missing.error;
  EXPECT_EQ(browse_start((dir / "a.jsonl").string()), dir.lexically_normal().string());
  EXPECT_EQ(browse_start((dir / "alpha").string()), (dir / "alpha").lexically_normal().string());
  EXPECT_EQ(browse_start((dir / "gone" / "x.jsonl").string()), fs::current_path().string());
  fs::remove_all(dir);
}
