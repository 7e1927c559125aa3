// runChild (lsp/server/child_process.h), which rcl.runtimeVerify runs rclc-world with: input in,
// output out without a deadlock on a large document, a stop kills the child, a missing program
// is a clear error. Real processes (cat, sh, sleep); no bound on time.
#include "server/child_process.h"

#include <csignal>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <thread>

namespace rcl::lsp {
namespace {

TEST(ChildProcess, PassesItsInputAndCollectsBothOutputs) {
  // 4 MiB, more than any pipe buffer: the input is written while the output is read.
  std::string input(4u << 20, 'x');
  input += "end\n";
  const ChildResult cat = runChild({"/bin/cat"}, input, {});
  EXPECT_EQ(cat.exitStatus, 0);
  EXPECT_FALSE(cat.stopped);
  EXPECT_EQ(cat.out, input);
  const ChildResult sh = runChild({"/bin/sh", "-c", "echo out; echo problem >&2; exit 2"}, "", {});
  EXPECT_EQ(sh.exitStatus, 2);
  EXPECT_EQ(sh.out, "out\n");
  EXPECT_EQ(sh.err, "problem\n");
}

TEST(ChildProcess, AChildThatReadsNothingDoesNotStopTheServer) {
  // The child exits without reading: the write fails (EPIPE), SIGPIPE does not kill us.
  const ChildResult r = runChild({"/bin/true"}, std::string(1u << 20, 'x'), {});
  EXPECT_EQ(r.exitStatus, 0);
}

TEST(ChildProcess, AStopKillsTheChild) {
  std::stop_source stop;
  std::thread canceller([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop.request_stop();
  });
  const ChildResult r = runChild({"/bin/sleep", "600"}, "", stop.get_token());
  canceller.join();
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.exitStatus, -1);
  EXPECT_EQ(r.signal, SIGKILL);
}

TEST(ChildProcess, AStopRequestedBeforeItStartsKillsItAtOnce) {
  std::stop_source stop;
  stop.request_stop();
  const ChildResult r = runChild({"/bin/sleep", "600"}, "", stop.get_token());
  EXPECT_TRUE(r.stopped);
}

TEST(ChildProcess, AMissingProgramIsNamed) {
  try {
    runChild({"/nonexistent/rclc-world", "lsp-verify"}, "slam;\n", {});
    FAIL() << "no exception";
  } catch (const ChildNotStarted& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "cannot run /nonexistent/rclc-world: No such file or directory"));
  }
}

} // namespace
} // namespace rcl::lsp
