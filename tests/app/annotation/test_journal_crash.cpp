// Kills a process that is writing the journal (SIGKILL, mid-stream) and shows that every change
// it had reported saved survives, and that reopening restores exactly the scripted state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <string>

#include "annotation_fixtures.h"
#include "app/studio/annotation/annotation_store.h"
#include "edit_script.h"

namespace app {
namespace {

using testing::TempDir;
using testing::write_sample_qa;

struct WriterRun {
  int64_t last_saved = 0;  // highest "saved N" the writer printed
  bool killed = false;     // died of our SIGKILL (not finished or failed on its own)
  std::string output;
};

// Starts journal_writer on `qa`, reads its stdout and SIGKILLs it once it has printed
// `kill_after` more saves than it started from.
WriterRun run_and_kill(const std::string& qa, int64_t kill_after, int64_t count) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    std::string count_arg = std::to_string(count);
    ::execl(SL_JOURNAL_WRITER, SL_JOURNAL_WRITER, qa.c_str(), count_arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  WriterRun run;
  int64_t seen = 0;
  std::string pending;
  char buf[4096];
  bool sent = false;
  for (;;) {
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the writer is gone
    pending.append(buf, static_cast<size_t>(n));
    size_t nl;
    while ((nl = pending.find('\n')) != std::string::npos) {
      std::string line = pending.substr(0, nl);
      pending.erase(0, nl + 1);
      run.output += line + "\n";
      long long v = 0;
      if (std::sscanf(line.c_str(), "saved %lld", &v) == 1) {
        run.last_saved = v;
        ++seen;
      }
    }
    if (!sent && seen >= kill_after) {
      ::kill(pid, SIGKILL);  // lines already in the pipe are still read below
      sent = true;
    }
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  run.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  return run;
}

TEST(JournalCrash, EverySavedChangeSurvivesSigkill) {
  TempDir dir;
  std::string qa = dir.file("qa.jsonl");
  write_sample_qa(qa);
  std::string ref_qa = dir.file("reference.jsonl");
  write_sample_qa(ref_qa);
  AnnotationStore reference(ref_qa);  // the same script applied in this process, never killed

  const int64_t count = 1000000;  // far more than it reaches before the kill
  int64_t total_saved = 0;
  for (int round = 0; round < 3; ++round) {
    WriterRun run = run_and_kill(qa, 25 + 10 * round, count);
    ASSERT_TRUE(run.killed) << "round " << round << ": the writer was not killed mid-stream:\n" << run.output;
    ASSERT_GT(run.last_saved, total_saved) << "round " << round;
    total_saved = run.last_saved;

    AnnotationStore reopened(qa);
    // Every change it reported saved is there (more may be: written but not yet printed).
    EXPECT_GE(reopened.saved_seq(), run.last_saved) << "round " << round;
    while (reference.saved_seq() < reopened.saved_seq()) {
      int64_t k = reference.saved_seq() + 1;
      ASSERT_EQ(testing::apply_scripted_edit(reference, k), k);
    }
    for (size_t i = 0; i < reopened.size(); ++i) {
      EXPECT_TRUE(same_state(reopened.state(i), reference.state(i))) << "round " << round << " record " << i;
    }
    EXPECT_EQ(reopened.undo_description(), reference.undo_description());
    EXPECT_EQ(reopened.redo_description(), reference.redo_description());
    total_saved = reopened.saved_seq();
    // The store closes here and the next round's writer continues the same journal.
  }
}

}  // namespace
}  // namespace app
