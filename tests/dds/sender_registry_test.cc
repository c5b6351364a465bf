// The map from participant GUID prefix to participant name.

#include "common/dds/sender_registry.h"

#include <gtest/gtest.h>

#include <thread>

namespace mocam::dds {
namespace {

using std::chrono::milliseconds;

GuidPrefix Prefix(std::uint8_t n) {
  GuidPrefix p{};
  p.fill(n);
  return p;
}

TEST(SenderRegistry, FindsNamesAndKeepsThemAfterTheParticipantLeft) {
  SenderRegistry r;
  EXPECT_FALSE(r.Find(Prefix(1)).has_value());
  r.Add(Prefix(1), "mocam/agent/r1");
  r.Add(Prefix(2), "mocam/coordinator");
  EXPECT_EQ(r.Find(Prefix(1)), "mocam/agent/r1");
  EXPECT_EQ(r.AliveNames(), (std::vector<std::string>{"mocam/agent/r1", "mocam/coordinator"}));
  r.MarkGone(Prefix(1));
  EXPECT_EQ(r.Find(Prefix(1)), "mocam/agent/r1");  // late samples still attributed
  EXPECT_EQ(r.AliveNames(), (std::vector<std::string>{"mocam/coordinator"}));
  EXPECT_FALSE(r.WaitForName("mocam/agent/r1", milliseconds(0)));
}

TEST(SenderRegistry, WaitsForADiscoveryThatIsAboutToHappen) {
  SenderRegistry r;
  EXPECT_FALSE(r.WaitFind(Prefix(3), milliseconds(5)).has_value());
  std::thread discovery([&] {
    std::this_thread::sleep_for(milliseconds(20));
    r.Add(Prefix(3), "mocam/agent/r3");
  });
  EXPECT_EQ(r.WaitFind(Prefix(3), milliseconds(5000)), "mocam/agent/r3");
  EXPECT_TRUE(r.WaitForName("mocam/agent/r3", milliseconds(5000)));
  discovery.join();
}

TEST(Guid, PrefixAndText) {
  Guid g{};
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(PrefixOf(g), (GuidPrefix{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(ToString(PrefixOf(g)), "00.01.02.03.04.05.06.07.08.09.0a.0b");
}

}  // namespace
}  // namespace mocam::dds
