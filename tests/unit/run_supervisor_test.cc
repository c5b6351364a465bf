// The coordinator's decisions: the ready check, failures, the recorder's progress, silent
// robots and the lost timeout (fake clock), adopting a run under way, the end's words.

#include "common/runtime/run_supervisor.h"

#include <gtest/gtest.h>

#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = SilenceWatch::Clock;

const std::string kRecorder = "mocam/recorder";

TEST(ProcessRoll, ReadyOnceEveryExpectedProcessSaidSo) {
  ProcessRoll roll({"a", "b", kRecorder}, kRecorder);
  EXPECT_FALSE(roll.AllReady());
  EXPECT_EQ(roll.NotReady(), " a b " + kRecorder);
  roll.OnStatus("a", ProcessState::kReady, 0);
  roll.OnStatus("stranger", ProcessState::kReady, 0);
  roll.OnStatus(kRecorder, ProcessState::kJoined, 0);
  EXPECT_FALSE(roll.AllReady());
  EXPECT_EQ(roll.NotReady(), " b " + kRecorder);
  roll.OnStatus("b", ProcessState::kReady, 0);
  roll.OnStatus(kRecorder, ProcessState::kReady, 0);
  EXPECT_TRUE(roll.AllReady());
  EXPECT_EQ(roll.NotReady(), "");
  EXPECT_EQ(roll.expected(), 3u);
}

TEST(ProcessRoll, AFailureIsNotedOnceAndEndsTheRun) {
  ProcessRoll roll({"a"}, kRecorder);
  EXPECT_FALSE(roll.Failed());
  EXPECT_TRUE(roll.OnStatus("b", ProcessState::kFailed, 0).first_failure);
  EXPECT_FALSE(roll.OnStatus("b", ProcessState::kFailed, 0).first_failure);
  EXPECT_TRUE(roll.OnStatus("a", ProcessState::kHolding, 0).holding);
  EXPECT_FALSE(roll.OnStatus("a", ProcessState::kRunning, 0).holding);
  EXPECT_EQ(roll.Failed(), "b");
  EXPECT_TRUE(roll.failed("b"));
  EXPECT_FALSE(roll.done("b"));
  roll.OnStatus(kRecorder, ProcessState::kDone, 0);
  EXPECT_TRUE(roll.done(kRecorder));
}

TEST(ProcessRoll, TheRecordersProgressOnlyMovesForward) {
  ProcessRoll roll({}, kRecorder);
  EXPECT_EQ(roll.recorder_first_missing(), 0u);
  roll.OnStatus(kRecorder, ProcessState::kRunning, 15);
  EXPECT_EQ(roll.recorder_first_missing(), 16u);
  roll.OnStatus(kRecorder, ProcessState::kRunning, 3);  // late report
  roll.OnStatus("a", ProcessState::kRunning, 99);       // not the recorder
  roll.OnStatus(kRecorder, ProcessState::kHolding, 99);
  EXPECT_EQ(roll.recorder_first_missing(), 16u);
}

TEST(SilenceWatch, ReportsOnceThenBackThenStopsAfterTheLostTimeout) {
  SilenceWatch watch(seconds(30));
  const Clock::time_point t0 = Clock::time_point(seconds(100));
  bool q1_stale = true;
  auto is_stale = [&](const std::string& id) { return id == "q1" && q1_stale; };
  auto r = watch.Update(t0, {"q1"}, is_stale);
  EXPECT_EQ(r.silent, std::vector<std::string>{"q1"});
  EXPECT_FALSE(r.stop);
  r = watch.Update(t0 + seconds(30), {"q1"}, is_stale);
  EXPECT_TRUE(r.silent.empty());  // once
  EXPECT_FALSE(r.stop);           // exactly the timeout: not yet
  q1_stale = false;
  r = watch.Update(t0 + seconds(31), {}, is_stale);
  EXPECT_EQ(r.back, std::vector<std::string>{"q1"});
  q1_stale = true;
  r = watch.Update(t0 + seconds(32), {"q1"}, is_stale);
  EXPECT_EQ(r.silent, std::vector<std::string>{"q1"});  // a new silence counts from now
  r = watch.Update(t0 + seconds(62), {"q1"}, is_stale);
  EXPECT_FALSE(r.stop);
  r = watch.Update(t0 + seconds(62) + milliseconds(1), {"q1"}, is_stale);
  EXPECT_EQ(r.stop, "q1");
  EXPECT_EQ(SilentReason("q1", watch.lost_timeout()), "robot q1 silent for more than 30 s");
}

TEST(RunUnderWayFinder, AdoptsTheRunOfARunningOrHoldingAgent) {
  RunUnderWayFinder finder({"mocam/agent/p1", "mocam/agent/q1"});
  EXPECT_FALSE(finder.OnStatus("mocam/recorder", ProcessState::kRunning, 5));
  EXPECT_FALSE(finder.OnStatus("mocam/agent/p1", ProcessState::kRunning, 0));  // no run id
  EXPECT_FALSE(finder.heard_all());
  EXPECT_EQ(finder.OnStatus("mocam/agent/q1", ProcessState::kHolding, 42), 42u);
}

TEST(RunUnderWayFinder, NoRunOnceEveryAgentWasHeardIdle) {
  RunUnderWayFinder finder({"mocam/agent/p1", "mocam/agent/q1"});
  finder.OnStatus("mocam/agent/p1", ProcessState::kJoined, 0);
  EXPECT_FALSE(finder.heard_all());
  finder.OnStatus("mocam/agent/q1", ProcessState::kReady, 7);
  EXPECT_TRUE(finder.heard_all());
}

TEST(DoneReason, SaysHowTheRunEnded) {
  const core::Scenario s = testing::PaperScenario1();
  core::RunSummary summary;
  summary.converged = true;
  summary.t_end = 12.5;
  EXPECT_EQ(DoneReason(s, summary), "converged at t = 12.5 s");
  summary.converged = false;
  summary.t_end = 40;
  EXPECT_EQ(DoneReason(s, summary), "t_max reached without convergence at t = 40 s");
  core::Stall stall;
  stall.t_from = 20;
  stall.t = 30;
  stall.L = 12.5;
  stall.robots = {0};
  stall.positions = {{1, 2}};
  summary.stall = stall;  // earlier than the end: the run went on (stop_when_stalled false)
  EXPECT_EQ(DoneReason(s, summary), "t_max reached without convergence at t = 40 s");
  summary.t_end = 30;
  EXPECT_EQ(DoneReason(s, summary),
            "stalled at t = 30 s (since t = 20 s), L = 12.5; not done: shadowee at (1, 2)");
}

}  // namespace
}  // namespace mocam::runtime
