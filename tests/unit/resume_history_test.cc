// The coordinator's choice of a resume point for a restarted agent.

#include "common/runtime/resume_history.h"

#include <gtest/gtest.h>

namespace mocam::runtime {
namespace {

RobotSample Sample(std::uint64_t step, int stage) {
  RobotSample s;
  s.robot = 1;
  s.step = step;
  s.stage = stage;
  s.t_s = 0.01 * static_cast<double>(step);
  return s;
}

TEST(ResumeHistory, EmptyHasNoResumePoint) {
  EXPECT_FALSE(ResumeHistory(true).Choose(std::nullopt));
  EXPECT_FALSE(ResumeHistory(false).Choose(3));
}

TEST(ResumeHistory, LockstepKeepsCommittedStatesOnceInOrder) {
  ResumeHistory h(true);
  for (std::uint64_t n = 0; n < 5; ++n) {
    for (int s = 0; s < 4; ++s) h.Keep(Sample(n, s));
  }
  h.Keep(Sample(3, 0));  // a republication
  EXPECT_EQ(h.size(), 5u);
  EXPECT_EQ(h.Choose(std::nullopt)->step, 4u);  // no recorder: the latest
}

TEST(ResumeHistory, LockstepGoesBackToTheFirstStepTheRecorderLacks) {
  ResumeHistory h(true);
  for (std::uint64_t n = 10; n < 50; ++n) h.Keep(Sample(n, 0));
  EXPECT_EQ(h.Choose(30)->step, 30u);
  EXPECT_EQ(h.Choose(49)->step, 49u);
  EXPECT_EQ(h.Choose(80)->step, 49u);  // the recorder is ahead of what we saw: the latest
  EXPECT_EQ(h.Choose(3)->step, 10u);   // history does not reach back: the oldest
}

TEST(ResumeHistory, LockstepHistoryIsBounded) {
  ResumeHistory h(true);
  for (std::uint64_t n = 0; n < 10 * ResumeHistory::kKeptSteps; ++n) h.Keep(Sample(n, 0));
  EXPECT_EQ(h.size(), ResumeHistory::kKeptSteps);
}

TEST(ResumeHistory, RealtimeKeepsTheLatest) {
  ResumeHistory h(false);
  h.Keep(Sample(7, 0));
  h.Keep(Sample(9, 0));
  EXPECT_EQ(h.size(), 1u);
  EXPECT_EQ(h.Choose(2)->step, 9u);  // the recorder's progress does not matter in real time
}

}  // namespace
}  // namespace mocam::runtime
