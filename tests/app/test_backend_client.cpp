// The studio's backend client against real child processes: `spatiallidar serve` on a small
// simulated dataroot (it must answer exactly what the checkpoint answers in process), and
// hostile backends (tests/app/backends/) that crash half-way through a reply, hang, write
// garbage or an invalid trace. Each must give one clear message within the time limit, stop
// the child, and leave the client usable after a restart; the worker must never block the
// thread that polls it.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "app/studio/backend_client.h"
#include "app/studio/live_source.h"
#include "app/studio/live_worker.h"
#include "app/studio/studio_data.h"

namespace fs = std::filesystem;
using namespace app;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kSource = SL_SOURCE_DIR;
const std::string kBackends = kSource + "/tests/app/backends/";
const std::string kCheckpoint = kSource + "/assets/model/spatiallidar_lm.ckpt";

std::string script(const std::string& name) { return "python3 " + kBackends + name; }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The message of what `f` throws ("" when it does not) and how long it took.
template <class F>
std::string error_of(F&& f, double* seconds = nullptr) {
  const auto t0 = Clock::now();
  std::string what;
  try {
    f();
  } catch (const std::exception& e) {
    what = e.what();
  }
  if (seconds) *seconds = seconds_since(t0);
  return what;
}

// Gone, or a zombie: the shell's child, killed with its process group, is reparented to init,
// which reaps it when it gets to it (in some containers never).
bool process_gone(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return true;
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z';
}

// SIGKILL is delivered asynchronously: on a loaded machine the process may take a moment to go.
bool gone_within(pid_t pid, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!process_gone(pid)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// One simulated scene of two keyframes (studio_fixture, as the studio's scripted tests use),
// the first keyframe loaded with its points, and a file for the fake backends' pids.
class BackendTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("sl_backend_" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    const std::string cmd = std::string(SL_FIXTURE_BIN) + " --out " + dir_->string() +
                            " --scenes 1 --frames 2 --seed 7 > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    data_ = new StudioData;
    open_dataroot(*data_, (*dir_ / "data").string());
    ASSERT_FALSE(data_->dataset->keyframes.empty());
    ensure_scene(*data_, data_->dataset->keyframes.front().sample_token);
    ASSERT_TRUE(data_->scene_error.empty()) << data_->scene_error;
    ASSERT_FALSE(data_->scene.points.empty());
    ASSERT_FALSE(data_->scene.lidar_path.empty());
    ::setenv("SL_FAKE_BACKEND_PIDS", (*dir_ / "pids").c_str(), 1);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete data_;
    delete dir_;
  }

  static const model::Scene& scene() { return data_->scene; }
  static std::string dataroot() { return (*dir_ / "data").string(); }
  static model::BackendSample sample() {
    model::BackendSample s;
    s.token = scene().sample_token;
    s.lidar_path = scene().lidar_path;
    return s;
  }
  // The pid the last fake backend wrote.
  static pid_t last_fake_pid() {
    std::ifstream f(*dir_ / "pids");
    pid_t pid = -1, p = 0;
    while (f >> p) pid = p;
    return pid;
  }

  static fs::path* dir_;
  static StudioData* data_;
};
fs::path* BackendTest::dir_ = nullptr;
StudioData* BackendTest::data_ = nullptr;

const char* kQuestion = "Where is the closest car to the ego vehicle?";

}  // namespace

TEST_F(BackendTest, ServeAnswersExactlyWhatTheCheckpointAnswersInProcess) {
  if (!LiveModel::built_with_network()) GTEST_SKIP() << "built without the network: no serve, no checkpoint";
  LiveModel m;
  m.load(kCheckpoint);
  const std::string desc = m.description();
  auto in_process = make_checkpoint_source(std::move(m));
  BackendOptions o;
  o.command = std::string(SL_CLI_BIN) + " serve --checkpoint " + kCheckpoint + " --dataroot " + dataroot();
  o.timeout = 120s;  // libtorch's start-up on a busy machine
  auto backend = make_backend_source(o);
  backend->start();
  EXPECT_EQ(backend->description(), desc + ", backend '" + o.command + "'");

  LiveAnswer a = in_process->answer(scene(), kQuestion, "q/0");
  LiveAnswer b = backend->answer(scene(), kQuestion, "q/0");
  EXPECT_FALSE(b.encoding_cached);
  EXPECT_GT(b.encode_ms, 0);
  ASSERT_TRUE(b.trace.pred_xy.has_value());
  EXPECT_FALSE(b.trace.proposals.empty());
  EXPECT_FALSE(b.trace.beta_index.empty());
  EXPECT_EQ(b.trace.qa_id, "q/0");
  for (model::Trace* t : {&a.trace, &b.trace}) t->encoder_ms = t->lm_ms = t->prl_ms = 0;  // wall times
  EXPECT_TRUE(a.trace == b.trace) << "answer '" << a.trace.answer_text << "' vs '" << b.trace.answer_text << "'";

  // The same scan again: no second encode; a typed question has no qa_id.
  LiveAnswer c = backend->answer(scene(), kQuestion, "");
  EXPECT_TRUE(c.encoding_cached);
  EXPECT_EQ(c.encode_ms, 0);
  EXPECT_EQ(c.trace.answer_text, a.trace.answer_text);

  // A request the backend refuses is an error reply; the backend goes on answering.
  model::Scene missing = scene();
  missing.sample_token = "no_such_sample";
  missing.lidar_path = "samples/LIDAR_TOP/no_such_scan.pcd.bin";
  const std::string err = error_of([&] { backend->answer(missing, kQuestion, ""); });
  EXPECT_NE(err.find("backend '" + o.command + "' refused encode: "), std::string::npos) << err;
  EXPECT_NE(err.find("no_such_scan"), std::string::npos) << err;
  EXPECT_EQ(backend->answer(scene(), kQuestion, "q/0").trace.answer_text, a.trace.answer_text);
}

TEST_F(BackendTest, CrashInTheMiddleOfAnAnswerIsNamedWithItsExitStatusAndStderr) {
  BackendClient c({script("crash_backend.py"), 5000ms});
  c.start();
  EXPECT_EQ(c.name(), "crash_backend");
  c.encode(sample());
  double s = 0;
  const std::string err = error_of([&] { c.answer(sample(), kQuestion, "q/0"); }, &s);
  EXPECT_NE(err.find("backend 'python3 "), std::string::npos) << err;
  EXPECT_NE(err.find("crash_backend.py' exited with status 3 in the middle of its reply to answer ("), std::string::npos)
      << err;
  EXPECT_NE(err.find("its stderr ended: crash_backend: giving up half-way"), std::string::npos) << err;
  EXPECT_LT(s, 5.0);
  EXPECT_FALSE(c.running());
  const std::string again = error_of([&] { c.encode(sample()); });
  EXPECT_NE(again.find("is not running (" + err + "): Restart backend starts it again"), std::string::npos) << again;
  c.restart();
  EXPECT_TRUE(c.running());
  c.encode(sample());
}

TEST_F(BackendTest, HangIsStoppedAtTheTimeLimitAndItsProcessKilled) {
  BackendClient c({script("hang_backend.py"), 2000ms});
  c.start();
  const pid_t python = last_fake_pid();
  ASSERT_GT(python, 0);
  EXPECT_FALSE(process_gone(python));
  double s = 0;
  const std::string err = error_of([&] { c.answer(sample(), kQuestion, "q/0"); }, &s);
  EXPECT_NE(err.find("hang_backend.py' did not answer within 2 s (answer); it was stopped"), std::string::npos) << err;
  EXPECT_GE(s, 1.9);
  EXPECT_LT(s, 4.0);
  EXPECT_FALSE(c.running());
  EXPECT_TRUE(gone_within(python, std::chrono::milliseconds(2000))) << "pid " << python;
  c.restart();
  EXPECT_EQ(c.name(), "hang_backend");
}

TEST_F(BackendTest, GarbageIsNotAReply) {
  BackendClient c({script("garbage_backend.py"), 5000ms});
  c.start();
  double s = 0;
  const std::string err = error_of([&] { c.answer(sample(), kQuestion, "q/0"); }, &s);
  EXPECT_NE(err.find("garbage_backend.py' wrote a line that is not a valid reply to answer (reply: expected one JSON "
                     "object per line"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("'<html><body>502 Bad Gateway</body></html>'"), std::string::npos) << err;
  EXPECT_LT(s, 5.0);
  EXPECT_FALSE(c.running());  // the stream is out of step: stopped
}

TEST_F(BackendTest, AnInvalidTraceIsCheckedLikeATraceFileRecord) {
  BackendClient c({script("bad_trace_backend.py"), 5000ms});
  c.start();
  const std::string err = error_of([&] { c.answer(sample(), kQuestion, "q/0"); });
  EXPECT_NE(err.find("bad_trace_backend.py' answered with an invalid trace: reply.trace"), std::string::npos) << err;
  EXPECT_NE(err.find("j_star: -1 in a record without proposals"), std::string::npos) << err;
  EXPECT_TRUE(c.running());  // a well-formed reply: the backend goes on
}

TEST_F(BackendTest, HelloWaitsForAStartUpLongerThanTheRequestLimit) {
  // A model that loads for 1.5 s before it reads: hello waits (start-up allowance), an answer
  // request would not.
  BackendClient c({"sleep 1.5; exec " + script("hang_backend.py"), 500ms, 10000ms});
  EXPECT_EQ(error_of([&] { c.start(); }), "");
  EXPECT_TRUE(c.running());
}

TEST_F(BackendTest, FailuresBeforeTheHelloAreNamed) {
  struct Case {
    std::string command, expect;
  };
  const Case cases[] = {
      {"exit 3", "backend 'exit 3' exited with status 3 before it replied to hello"},
      {"no_such_backend_xyz", "exited with status 127 before it replied to hello; its stderr ended: "},
      {"sleep 30", "backend 'sleep 30' did not answer within 1 s (hello); it was stopped"},
      {"echo '{\"id\":1,\"ok\":true,\"name\":\"x\",\"protocol\":9}'; sleep 30", "speaks protocol 9; this studio speaks 1"},
      {"echo '{\"id\":7,\"ok\":true}'; sleep 30", "replied with id 7 to request 1 (hello)"},
      {"echo '{\"id\":null,\"ok\":false,\"error\":\"no model here\"}'; sleep 30", "refused hello: no model here"},
      {"echo '[1, 2]'", "not a valid reply to hello (reply: expected a JSON object, got array)"},
      {"exec 1>&-; sleep 30", "backend 'exec 1>&-; sleep 30' closed its stdout before it replied to hello"},
  };
  for (const Case& k : cases) {
    BackendClient c({k.command, 1000ms, 1000ms});  // hello's start-up allowance cut to 1 s too
    double s = 0;
    const std::string err = error_of([&] { c.start(); }, &s);
    EXPECT_NE(err.find(k.expect), std::string::npos) << k.command << "\n  got: " << err;
    EXPECT_LT(s, 2.5) << k.command;
  }
}

TEST_F(BackendTest, InterruptFromAnotherThreadEndsAWaitAtOnce) {
  BackendClient c({script("hang_backend.py"), 30000ms});
  c.start();
  std::thread t([&] {
    std::this_thread::sleep_for(300ms);
    c.interrupt();
  });
  double s = 0;
  const std::string err = error_of([&] { c.answer(sample(), kQuestion, ""); }, &s);
  t.join();
  EXPECT_NE(err.find("was stopped during answer"), std::string::npos) << err;
  EXPECT_LT(s, 2.0);
  EXPECT_FALSE(c.running());
}

TEST_F(BackendTest, WorkerNeverBlocksThePollingThread) {
  BackendOptions o{script("hang_backend.py"), 2000ms};
  LiveWorker w(make_backend_source(o));
  LiveJob start;
  start.kind = LiveJobKind::start;
  w.submit(start);
  auto hello = w.wait();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ(hello->error, "");
  EXPECT_EQ(w.description(), "hang_backend (hostile), backend '" + o.command + "'");

  LiveJob job;
  job.scene = scene();
  job.question = kQuestion;
  job.for_id = job.qa_id = "q/0";
  w.submit(job);
  const auto t0 = Clock::now();
  double slowest_poll = 0;
  std::optional<LiveResult> r;
  while (!r && seconds_since(t0) < 10) {  // a UI's frames
    const auto p0 = Clock::now();
    r = w.poll();
    const std::string busy = w.busy_text();
    slowest_poll = std::max(slowest_poll, seconds_since(p0));
    if (!r) {
      EXPECT_TRUE(busy == "queued" || busy.rfind("answering (", 0) == 0) << busy;
    }
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(r.has_value());
  EXPECT_GE(seconds_since(t0), 1.9);
  EXPECT_LT(slowest_poll, 0.05);
  EXPECT_FALSE(r->answer.has_value());
  EXPECT_EQ(r->for_id, "q/0");
  EXPECT_NE(r->error.find("did not answer within 2 s"), std::string::npos) << r->error;

  // Restart: hello again; then a worker destroyed in the middle of a hang ends at once.
  w.restart();
  auto again = w.wait();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->kind, LiveJobKind::restart);
  EXPECT_EQ(again->error, "");
  EXPECT_FALSE(w.wait().has_value());  // nothing left: no wait
  auto w2 = std::make_unique<LiveWorker>(make_backend_source({script("hang_backend.py"), 30000ms}));
  w2->submit(start);
  w2->submit(job);
  std::this_thread::sleep_for(1000ms);
  EXPECT_TRUE(w2->busy());
  const auto d0 = Clock::now();
  w2.reset();
  EXPECT_LT(seconds_since(d0), 2.0);
}

TEST(BackendProtocol, RequestLinesReadBackAsWritten) {
  model::BackendRequest r;
  r.id = "12";
  r.op = "answer";
  r.sample.token = "t1";
  r.sample.lidar_path = "samples/LIDAR_TOP/t1.pcd.bin";
  r.question = "Where is the \"closest\" car?";
  r.qa_id = "t1/localization/0";
  const model::BackendRequest back = model::parse_backend_request(model::format_backend_request(r));
  EXPECT_EQ(back.id, "12");
  EXPECT_EQ(back.op, "answer");
  EXPECT_EQ(back.sample.token, "t1");
  EXPECT_EQ(back.sample.lidar_path, r.sample.lidar_path);
  EXPECT_EQ(back.question, r.question);
  EXPECT_EQ(back.qa_id, r.qa_id);
  r.op = "encode";
  r.sample.inline_points = true;
  r.sample.points = {{1.5f, -2.0f, 0.25f, 7.0f, 3.0f}, {0.0f, 1e-3f, -1.0f, 0.0f, 31.0f}};
  const model::BackendRequest pts = model::parse_backend_request(model::format_backend_request(r));
  ASSERT_EQ(pts.sample.points.size(), 2u);
  EXPECT_EQ(pts.sample.points[1].y, 1e-3f);
  EXPECT_EQ(pts.sample.points[1].ring, 31.0f);
  r.op = "hello";
  EXPECT_EQ(model::format_backend_request(r), "{\"id\":12,\"op\":\"hello\"}");
}

TEST(BackendProtocol, RepliesAreChecked) {
  const auto reply = model::parse_backend_reply("{\"id\":3,\"ok\":true,\"name\":\"m\",\"variant\":\"v\",\"protocol\":1}");
  EXPECT_EQ(reply.id, "3");
  EXPECT_TRUE(reply.ok);
  EXPECT_EQ(reply.name, "m");
  EXPECT_EQ(reply.protocol, 1);
  const auto refused = model::parse_backend_reply("{\"id\":4,\"ok\":false,\"error\":\"ValueError: no\"}");
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.error, "ValueError: no");
  const auto traced = model::parse_backend_reply("{\"id\":5,\"ok\":true,\"trace\":{\"a\":0.1}}");
  EXPECT_EQ(traced.trace_json, "{\"a\":0.1}");
  for (const char* bad : {"", "garbage", "[]", "{\"id\":1}", "{\"ok\":1}", "{\"ok\":false}", "{\"ok\":false,\"error\":2}",
                          "{\"ok\":true,\"trace\":[1]}", "{\"ok\":true,\"protocol\":\"1\"}",
                          "{\"ok\":true,\"protocol\":1e999}"})  // a number no double holds (found by the fuzzer)
    EXPECT_THROW(model::parse_backend_reply(bad), std::runtime_error) << bad;
}
