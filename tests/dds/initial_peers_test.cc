// Unicast initial peers of the lan profile (MOCAM_DDS_PEERS / ParticipantOptions::peers): the
// strict parser and where the setting is accepted. Pure: an injected environment, no DDS.

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "common/dds/participant_options.h"

namespace mocam::dds {
namespace {

// The message of the DdsConfigError that ParseInitialPeers(text) throws, or "" if it parses.
std::string ParseError(const std::string& text) {
  try {
    ParseInitialPeers(text);
  } catch (const DdsConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseInitialPeers, AcceptsCanonicalIPv4UnicastAddressesInOrder) {
  EXPECT_EQ(ParseInitialPeers("10.231.0.1"), std::vector<std::string>{"10.231.0.1"});
  EXPECT_EQ(ParseInitialPeers("10.231.0.2;192.168.1.20;172.16.0.9;1.0.0.0;223.255.255.255"),
            (std::vector<std::string>{"10.231.0.2", "192.168.1.20", "172.16.0.9", "1.0.0.0",
                                      "223.255.255.255"}));
  std::string many;
  for (std::size_t i = 1; i <= kMaxInitialPeers; ++i) {
    many += (many.empty() ? "" : ";") + std::string("10.0.0.") + std::to_string(i);
  }
  EXPECT_EQ(ParseInitialPeers(many).size(), kMaxInitialPeers);
}

TEST(ParseInitialPeers, RefusesEverythingElseNamingTheEntryAndTheRule) {
  struct Case {
    const char* text;
    const char* entry;  // quoted in the message
    const char* rule;   // part of the message
  };
  const std::vector<Case> cases = {
      {"", "''", "empty entry"},
      {"10.0.0.1;", "'10.0.0.1;'", "empty entry"},
      {";10.0.0.1", "';10.0.0.1'", "empty entry"},
      {"10.0.0.1;;10.0.0.2", "'10.0.0.1;;10.0.0.2'", "empty entry"},
      {"10.0.0.1:7410", "'10.0.0.1:7410'", "without a port"},
      {"robot-a.local", "'robot-a.local'", "dotted-quad"},
      {"10.0.0", "'10.0.0'", "dotted-quad"},
      {"10.0.0.1.5", "'10.0.0.1.5'", "dotted-quad"},
      {"10.0.0.", "'10.0.0.'", "dotted-quad"},
      {"10..0.1", "'10..0.1'", "dotted-quad"},
      {"10.0.0.256", "'10.0.0.256'", "0..255"},
      {"10.0.0.01", "'10.0.0.01'", "leading zeros"},
      {"010.0.0.1", "'010.0.0.1'", "leading zeros"},
      {" 10.0.0.1", "' 10.0.0.1'", "dotted-quad"},
      {"10.0.0.1 ", "'10.0.0.1 '", "dotted-quad"},
      {"10.0.0.-1", "'10.0.0.-1'", "dotted-quad"},
      {"0x0a.0.0.1", "'0x0a.0.0.1'", "dotted-quad"},
      {"0.0.0.0", "'0.0.0.0'", "not a host address"},
      {"0.1.2.3", "'0.1.2.3'", "not a host address"},
      {"127.0.0.1", "'127.0.0.1'", "loopback"},
      {"127.1.2.3", "'127.1.2.3'", "loopback"},
      {"239.255.0.1", "'239.255.0.1'", "multicast"},
      {"224.0.0.1", "'224.0.0.1'", "multicast"},
      {"255.255.255.255", "'255.255.255.255'", "broadcast"},
      {"240.0.0.1", "'240.0.0.1'", "reserved"},
      {"10.0.0.1;10.0.0.2;10.0.0.1", "'10.0.0.1'", "listed twice"},
  };
  for (const Case& c : cases) {
    const std::string e = ParseError(c.text);
    EXPECT_NE(e.find(c.entry), std::string::npos) << "text '" << c.text << "': " << e;
    EXPECT_NE(e.find(c.rule), std::string::npos) << "text '" << c.text << "': " << e;
  }
  std::string too_many;
  for (std::size_t i = 1; i <= kMaxInitialPeers + 1; ++i) {
    too_many += (too_many.empty() ? "" : ";") + std::string("10.0.0.") + std::to_string(i);
  }
  const std::string e = ParseError(too_many);
  EXPECT_NE(e.find("more than " + std::to_string(kMaxInitialPeers)), std::string::npos) << e;
}

class InitialPeersOptionsTest : public ::testing::Test {
 protected:
  ResolvedParticipantOptions Resolve(ParticipantOptions options) {
    options.name = "mocam/agent/prey";
    return ResolveParticipantOptions(options,
                                     [this](const char* var) -> std::optional<std::string> {
                                       auto it = env_.find(var);
                                       if (it == env_.end()) return std::nullopt;
                                       return it->second;
                                     });
  }
  std::string ErrorOf(ParticipantOptions options) {
    try {
      Resolve(std::move(options));
    } catch (const DdsConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::map<std::string, std::string> env_;
};

TEST_F(InitialPeersOptionsTest, UnsetMeansMulticastDiscovery) {
  env_["MOCAM_DDS_PROFILE"] = "lan";
  env_["MOCAM_DDS_INTERFACE"] = "eth1";
  EXPECT_TRUE(Resolve({}).peers.empty());
  env_["MOCAM_DDS_PEERS"] = "";  // set to empty counts as unset, as for every variable
  EXPECT_TRUE(Resolve({}).peers.empty());
}

TEST_F(InitialPeersOptionsTest, FromTheEnvironmentOrTheOptionWhichWins) {
  env_["MOCAM_DDS_PROFILE"] = "lan";
  env_["MOCAM_DDS_INTERFACE"] = "eth1";
  env_["MOCAM_DDS_PEERS"] = "10.231.0.1;10.231.0.3";
  EXPECT_EQ(Resolve({}).peers, (std::vector<std::string>{"10.231.0.1", "10.231.0.3"}));
  ParticipantOptions o;
  o.peers = "192.168.7.2";
  EXPECT_EQ(Resolve(o).peers, std::vector<std::string>{"192.168.7.2"});
}

TEST_F(InitialPeersOptionsTest, ABadListNamesTheVariable) {
  env_["MOCAM_DDS_PROFILE"] = "lan";
  env_["MOCAM_DDS_INTERFACE"] = "eth1";
  env_["MOCAM_DDS_PEERS"] = "10.231.0.1,10.231.0.2";
  const std::string e = ErrorOf({});
  EXPECT_NE(e.find("MOCAM_DDS_PEERS"), std::string::npos) << e;
  EXPECT_NE(e.find("'10.231.0.1,10.231.0.2'"), std::string::npos) << e;
  ParticipantOptions o;
  o.peers = "127.0.0.1";
  const std::string eo = ErrorOf(o);
  EXPECT_NE(eo.find("option peers"), std::string::npos) << eo;
  EXPECT_NE(eo.find("loopback"), std::string::npos) << eo;
}

TEST_F(InitialPeersOptionsTest, RefusedWithEveryProfileButLan) {
  env_["MOCAM_DDS_PEERS"] = "10.231.0.2";
  std::string e = ErrorOf({});  // the default local profile
  EXPECT_NE(e.find("MOCAM_DDS_PEERS='10.231.0.2'"), std::string::npos) << e;
  EXPECT_NE(e.find("only used by profile lan"), std::string::npos) << e;
  EXPECT_NE(e.find("not by local"), std::string::npos) << e;

  env_["MOCAM_DDS_PROFILE"] = "discovery-server";
  env_["MOCAM_DISCOVERY_SERVER"] = "10.231.0.1:11811";
  e = ErrorOf({});
  EXPECT_NE(e.find("not by discovery-server"), std::string::npos) << e;
}

TEST_F(InitialPeersOptionsTest, LanStillNeedsItsInterface) {
  env_["MOCAM_DDS_PROFILE"] = "lan";
  env_["MOCAM_DDS_PEERS"] = "10.231.0.2";
  EXPECT_NE(ErrorOf({}).find("needs a network interface"), std::string::npos);
}

}  // namespace
}  // namespace mocam::dds
