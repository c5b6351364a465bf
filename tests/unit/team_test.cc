// The team name (common/core/team.h): its rule, checked over every byte value, and the private
// team of `mocam run`.

#include "common/core/team.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace mocam::core {
namespace {

TEST(TeamTest, DefaultTeamIsValid) { EXPECT_EQ(TeamNameProblem(kDefaultTeam), ""); }

TEST(TeamTest, AcceptsPrintableNamesUpToTheLimit) {
  for (const char* name : {"a", "mocam", "lab-2.robots_A", "paper-scenario-1-0badcafe", "x/y:z"}) {
    EXPECT_EQ(TeamNameProblem(name), "") << name;
  }
  EXPECT_EQ(TeamNameProblem(std::string(kMaxTeamNameLength, 'a')), "");
}

TEST(TeamTest, RefusesEmptyAndTooLongNames) {
  EXPECT_NE(TeamNameProblem("").find("empty"), std::string::npos);
  const std::string problem = TeamNameProblem(std::string(kMaxTeamNameLength + 1, 'a'));
  EXPECT_NE(problem.find("at most 64 characters"), std::string::npos) << problem;
}

// Every byte value in the middle of a name: exactly the printable ASCII characters other than
// space and the four partition wildcards and their escape are allowed.
TEST(TeamTest, EveryByteValue) {
  const std::set<char> wildcards = {'*', '?', '[', ']', '\\'};
  for (int b = 0; b < 256; ++b) {
    const char c = static_cast<char>(b);
    const std::string name = std::string("team") + c + "x";
    const std::string problem = TeamNameProblem(name);
    const bool printable = b > ' ' && b <= '~';
    const bool allowed = printable && wildcards.count(c) == 0;
    EXPECT_EQ(problem.empty(), allowed) << "byte " << b << ": " << problem;
    if (!allowed) {
      EXPECT_NE(problem.find("(character 5)"), std::string::npos) << problem;
    }
    if (wildcards.count(c) != 0) {
      EXPECT_NE(problem.find("wildcard"), std::string::npos) << problem;
    }
  }
}

TEST(TeamTest, PrivateTeamIsTheScenarioNameAndEightHexDigits) {
  EXPECT_EQ(PrivateTeamName("paper-scenario-1", 0x0badcafeU), "paper-scenario-1-0badcafe");
  EXPECT_EQ(PrivateTeamName("paper-scenario-1", 1U), "paper-scenario-1-00000001");
  EXPECT_NE(PrivateTeamName("s", 1U), PrivateTeamName("s", 2U));
  EXPECT_EQ(TeamNameProblem(PrivateTeamName("paper-scenario-1", 0xffffffffU)), "");
}

TEST(TeamTest, PrivateTeamIsAlwaysValid) {
  const std::string long_name(200, 'n');
  const std::string team = PrivateTeamName(long_name, 42U);
  EXPECT_EQ(team.size(), kMaxTeamNameLength);
  EXPECT_EQ(team.substr(team.size() - 9), "-0000002a");
  EXPECT_EQ(TeamNameProblem(team), "");
  // Not a valid scenario name, but still a valid team: wildcards and spaces become '_'.
  EXPECT_EQ(PrivateTeamName("a b*c", 0U), "a_b_c-00000000");
  EXPECT_EQ(PrivateTeamName("", 0U), "mocam-00000000");
}

}  // namespace
}  // namespace mocam::core
