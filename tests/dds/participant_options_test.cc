// Resolution of participant options against the environment (an injected map, not the real
// environment), and their error messages.

#include "common/dds/participant_options.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mocam::dds {
namespace {

class ParticipantOptionsTest : public ::testing::Test {
 protected:
  ResolvedParticipantOptions RunResolve(ParticipantOptions options) {
    if (options.name.empty()) options.name = "mocam/coordinator";
    return ResolveParticipantOptions(options, Env());
  }

  // The error message of resolving `options`, or "" if it resolved.
  std::string ErrorOf(ParticipantOptions options) {
    try {
      RunResolve(std::move(options));
    } catch (const DdsConfigError& e) {
      return e.what();
    }
    return "";
  }

  EnvLookup Env() const {
    return [this](const char* var) -> std::optional<std::string> {
      auto it = env_.find(var);
      if (it == env_.end()) return std::nullopt;
      return it->second;
    };
  }

  std::map<std::string, std::string> env_;
};

TEST_F(ParticipantOptionsTest, DefaultsAreTheConfinedLocalProfile) {
  const ResolvedParticipantOptions r = RunResolve({});
  EXPECT_EQ(r.profile, Profile::kLocal);
  EXPECT_EQ(r.domain_id, kDefaultDomainId);
  EXPECT_EQ(r.name, "mocam/coordinator");
  EXPECT_TRUE(r.profiles_dir.empty());
  EXPECT_EQ(r.team, "mocam");
}

TEST_F(ParticipantOptionsTest, TeamFromOptionOrEnvironment) {
  env_["MOCAM_TEAM"] = "lab-a";
  EXPECT_EQ(RunResolve({}).team, "lab-a");
  ParticipantOptions o;
  o.team = "lab-b";
  EXPECT_EQ(RunResolve(o).team, "lab-b");
  // Set but empty, as setup scripts export it: unset.
  env_["MOCAM_TEAM"] = "";
  EXPECT_EQ(RunResolve({}).team, std::string(core::kDefaultTeam));
}

TEST_F(ParticipantOptionsTest, BadTeamNamesTheOriginValueAndRule) {
  env_["MOCAM_TEAM"] = "lab*";
  EXPECT_EQ(ErrorOf({}),
            "MOCAM_TEAM='lab*': '*' (character 4) is a DDS partition wildcard or escape; it would "
            "match other teams' partitions");
  env_.clear();
  ParticipantOptions o;
  o.team = "two words";
  EXPECT_EQ(ErrorOf(o),
            "option team='two words': only printable ASCII characters other than space are "
            "allowed, not byte 32 (character 4)");
}

TEST_F(ParticipantOptionsTest, NameIsRequired) {
  EXPECT_THROW(ResolveParticipantOptions({}, Env()), DdsConfigError);
}

TEST_F(ParticipantOptionsTest, ProfileFromOptionOrEnvironment) {
  env_["MOCAM_DDS_PROFILE"] = "discovery-server";
  env_["MOCAM_DISCOVERY_SERVER"] = "127.0.0.1:11811";
  EXPECT_EQ(RunResolve({}).profile, Profile::kDiscoveryServer);
  ParticipantOptions o;
  o.profile = Profile::kLocal;  // the option wins
  EXPECT_EQ(RunResolve(o).profile, Profile::kLocal);

  env_["MOCAM_DDS_PROFILE"] = "wan";
  const std::string e = ErrorOf({});
  EXPECT_NE(e.find("MOCAM_DDS_PROFILE='wan'"), std::string::npos) << e;
  EXPECT_NE(e.find("local, lan or discovery-server"), std::string::npos) << e;
}

TEST_F(ParticipantOptionsTest, DomainIdPrecedenceAndRange) {
  env_["ROS_DOMAIN_ID"] = "17";
  EXPECT_EQ(RunResolve({}).domain_id, 17);
  env_["MOCAM_DOMAIN_ID"] = "23";
  EXPECT_EQ(RunResolve({}).domain_id, 23);
  ParticipantOptions o;
  o.domain_id = 151;
  EXPECT_EQ(RunResolve(o).domain_id, 151);

  for (const char* bad : {"abc", "-1", "233", " 5", "5 ", "1e2", "0x10", "99999999999"}) {
    env_["MOCAM_DOMAIN_ID"] = bad;
    const std::string e = ErrorOf({});
    EXPECT_NE(e.find("MOCAM_DOMAIN_ID"), std::string::npos) << "value '" << bad << "': " << e;
    EXPECT_NE(e.find("[0, 232]"), std::string::npos) << e;
  }
  env_["MOCAM_DOMAIN_ID"] = "";  // empty counts as unset: ROS_DOMAIN_ID applies
  EXPECT_EQ(RunResolve({}).domain_id, 17);
  env_["MOCAM_DOMAIN_ID"] = "232";
  EXPECT_EQ(RunResolve({}).domain_id, 232);
  o.domain_id = 300;
  EXPECT_NE(ErrorOf(o).find("option domain_id='300'"), std::string::npos) << ErrorOf(o);
}

TEST_F(ParticipantOptionsTest, LanNeedsAnExplicitInterface) {
  ParticipantOptions o;
  o.profile = Profile::kLan;
  EXPECT_NE(ErrorOf(o).find("needs a network interface"), std::string::npos);
  env_["MOCAM_DDS_INTERFACE"] = "eth1";
  EXPECT_EQ(RunResolve(o).interface, "eth1");
  o.interface = "wlan0";
  EXPECT_EQ(RunResolve(o).interface, "wlan0");
}

TEST_F(ParticipantOptionsTest, RosDiscoveryServerIsRefusedForSimpleDiscovery) {
  env_["ROS_DISCOVERY_SERVER"] = "10.1.2.3:11811";
  EXPECT_NE(ErrorOf({}).find("ROS_DISCOVERY_SERVER"), std::string::npos);
  ParticipantOptions o;
  o.profile = Profile::kLan;
  o.interface = "eth1";
  EXPECT_NE(ErrorOf(o).find("ROS_DISCOVERY_SERVER"), std::string::npos);
  // ... and is the fallback address of the discovery-server profile.
  o.profile = Profile::kDiscoveryServer;
  EXPECT_EQ(RunResolve(o).discovery_server, "10.1.2.3:11811");
  env_["MOCAM_DISCOVERY_SERVER"] = "127.0.0.1:11900";
  EXPECT_EQ(RunResolve(o).discovery_server, "127.0.0.1:11900");
}

TEST_F(ParticipantOptionsTest, EnvironmentFileIsRefusedForSimpleDiscovery) {
  env_["FASTDDS_ENVIRONMENT_FILE"] = "/etc/fastdds.json";
  EXPECT_NE(ErrorOf({}).find("FASTDDS_ENVIRONMENT_FILE"), std::string::npos);
}

TEST_F(ParticipantOptionsTest, DiscoveryServerProfileNeedsAValidServerList) {
  ParticipantOptions o;
  o.profile = Profile::kDiscoveryServer;
  EXPECT_NE(ErrorOf(o).find("needs a server"), std::string::npos);
  o.discovery_server = "127.0.0.1:0";
  EXPECT_NE(ErrorOf(o).find("[1, 65535]"), std::string::npos);
}

TEST_F(ParticipantOptionsTest, ProfilesDirFromEnvironment) {
  env_["MOCAM_DDS_PROFILES_DIR"] = "/opt/mocam/profiles";
  EXPECT_EQ(RunResolve({}).profiles_dir, "/opt/mocam/profiles");
}

TEST_F(ParticipantOptionsTest, DropPercentIsUnsetByDefault) {
  EXPECT_FALSE(RunResolve({}).drop_percent.has_value());
  env_["MOCAM_DDS_DROP_PERCENT"] = "";  // empty counts as unset
  EXPECT_FALSE(RunResolve({}).drop_percent.has_value());
}

TEST_F(ParticipantOptionsTest, DropPercentFromOptionOrEnvironment) {
  for (const auto& [text, value] :
       std::vector<std::pair<std::string, int>>{{"0", 0}, {"10", 10}, {"30", 30}, {"90", 90}}) {
    env_["MOCAM_DDS_DROP_PERCENT"] = text;
    const ResolvedParticipantOptions r = RunResolve({});
    ASSERT_TRUE(r.drop_percent.has_value()) << text;
    EXPECT_EQ(*r.drop_percent, value);
    EXPECT_EQ(r.profile, Profile::kLocal);
  }
  ParticipantOptions o;
  o.drop_percent = 20;  // the option wins
  EXPECT_EQ(RunResolve(o).drop_percent, 20);
}

TEST_F(ParticipantOptionsTest, DropPercentIsStrictlyValidated) {
  for (const char* bad : {"abc", "-1", "91", "100", "255", " 5", "5 ", "5%", "1e1", "0x10", "10.5",
                          "+10", "99999999999"}) {
    env_["MOCAM_DDS_DROP_PERCENT"] = bad;
    const std::string e = ErrorOf({});
    EXPECT_NE(e.find(std::string("MOCAM_DDS_DROP_PERCENT='") + bad + "'"), std::string::npos)
        << "value '" << bad << "': " << e;
    EXPECT_NE(e.find("integer percentage in [0, 90]"), std::string::npos) << e;
  }
  env_.erase("MOCAM_DDS_DROP_PERCENT");
  ParticipantOptions o;
  o.drop_percent = 95;
  EXPECT_NE(ErrorOf(o).find("option drop_percent='95'"), std::string::npos) << ErrorOf(o);
  o.drop_percent = -3;
  EXPECT_NE(ErrorOf(o).find("option drop_percent='-3'"), std::string::npos) << ErrorOf(o);
}

TEST_F(ParticipantOptionsTest, DataSharingIsOffUnlessAsked) {
  EXPECT_EQ(RunResolve({}).data_sharing, kDefaultDataSharing);
  EXPECT_FALSE(kDefaultDataSharing);
  env_["MOCAM_DDS_DATA_SHARING"] = "";  // empty counts as unset
  EXPECT_FALSE(RunResolve({}).data_sharing);
  env_["MOCAM_DDS_DATA_SHARING"] = "auto";
  EXPECT_TRUE(RunResolve({}).data_sharing);
  ParticipantOptions o;
  o.data_sharing = false;  // the option wins
  EXPECT_FALSE(RunResolve(o).data_sharing);
  env_["MOCAM_DDS_DATA_SHARING"] = "off";
  EXPECT_FALSE(RunResolve({}).data_sharing);
  o.data_sharing = true;
  EXPECT_TRUE(RunResolve(o).data_sharing);
}

TEST_F(ParticipantOptionsTest, DataSharingIsValidatedAndRefusedUnderMessageLoss) {
  for (const char* bad : {"on", "AUTO", "1", "true", " auto"}) {
    env_["MOCAM_DDS_DATA_SHARING"] = bad;
    const std::string e = ErrorOf({});
    EXPECT_NE(e.find(std::string("MOCAM_DDS_DATA_SHARING='") + bad + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("auto"), std::string::npos) << e;
  }
  env_["MOCAM_DDS_DATA_SHARING"] = "auto";
  env_["MOCAM_DDS_DROP_PERCENT"] = "10";
  const std::string e = ErrorOf({});
  EXPECT_NE(e.find("bypasses the message loss"), std::string::npos) << e;
  env_["MOCAM_DDS_DATA_SHARING"] = "off";  // no data-sharing under loss: accepted
  EXPECT_FALSE(RunResolve({}).data_sharing);
}

TEST_F(ParticipantOptionsTest, DropPercentIsRefusedOutsideTheLocalProfile) {
  env_["MOCAM_DDS_DROP_PERCENT"] = "10";
  env_["MOCAM_DDS_INTERFACE"] = "eth1";
  env_["MOCAM_DDS_PROFILE"] = "lan";
  std::string e = ErrorOf({});
  EXPECT_NE(e.find("MOCAM_DDS_DROP_PERCENT='10'"), std::string::npos) << e;
  EXPECT_NE(e.find("profile local only"), std::string::npos) << e;
  EXPECT_NE(e.find("not with lan"), std::string::npos) << e;
  env_["MOCAM_DDS_PROFILE"] = "discovery-server";
  env_["MOCAM_DISCOVERY_SERVER"] = "127.0.0.1:11811";
  e = ErrorOf({});
  EXPECT_NE(e.find("not with discovery-server"), std::string::npos) << e;
  env_["MOCAM_DDS_DROP_PERCENT"] = "0";  // set at all: refused, not silently ignored
  EXPECT_NE(ErrorOf({}).find("profile local only"), std::string::npos);
}

TEST(DiscoveryServers, ParseLikeRosDiscoveryServer) {
  auto s = ParseDiscoveryServers("127.0.0.1:11811");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].host, "127.0.0.1");
  EXPECT_EQ(s[0].port, 11811);
  EXPECT_EQ(s[0].server_id, 0);

  s = ParseDiscoveryServers(";10.0.0.2:1234;robot-base");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].server_id, 1);
  EXPECT_EQ(s[0].port, 1234);
  EXPECT_EQ(s[1].server_id, 2);
  EXPECT_EQ(s[1].host, "robot-base");
  EXPECT_EQ(s[1].port, 11811);

  EXPECT_THROW(ParseDiscoveryServers(""), DdsConfigError);
  EXPECT_THROW(ParseDiscoveryServers(";;"), DdsConfigError);
  EXPECT_THROW(ParseDiscoveryServers(":11811"), DdsConfigError);
  EXPECT_THROW(ParseDiscoveryServers("h:port"), DdsConfigError);
  EXPECT_THROW(ParseDiscoveryServers("h:70000"), DdsConfigError);
}

TEST(Profiles, NamesRoundTrip) {
  for (Profile p : {Profile::kLocal, Profile::kLan, Profile::kDiscoveryServer}) {
    EXPECT_EQ(ParseProfile(ToString(p)), p);
  }
  EXPECT_FALSE(ParseProfile("LOCAL").has_value());
}

}  // namespace
}  // namespace mocam::dds
