// The participant QoS of the lan profile with and without unicast initial peers. Only the QoS
// is built (ParticipantQosFor); no participant is created, so nothing is sent anywhere. The
// interface is `lo`, the one interface every machine has; the peers are private addresses that
// are never contacted.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/dds/participant.h"

namespace mocam::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::LocatorList_t;

ResolvedParticipantOptions LanOptions(std::vector<std::string> peers) {
  ResolvedParticipantOptions o;
  o.profile = Profile::kLan;
  o.domain_id = 151;
  o.interface = "lo";
  o.peers = std::move(peers);
  o.name = "mocam/agent/prey";
  return o;
}

std::vector<std::string> Addresses(const LocatorList_t& list) {
  std::vector<std::string> v;
  for (const auto& l : list) v.push_back(IPLocator::toIPv4string(l));
  return v;
}

std::vector<std::string> UdpWhitelist(const fdds::DomainParticipantQos& qos) {
  for (const auto& t : qos.transport().user_transports) {
    if (auto udp =
            std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      return udp->interfaceWhiteList;
    }
  }
  return {};
}

TEST(LanPeersQos, WithoutPeersDiscoveryIsLeftToMulticast) {
  const fdds::DomainParticipantQos qos = ParticipantQosFor(LanOptions({}));
  const auto& b = qos.wire_protocol().builtin;
  EXPECT_EQ(UdpWhitelist(qos), std::vector<std::string>{"127.0.0.1"});
  // Fast DDS fills in the multicast discovery locators when these are empty.
  EXPECT_TRUE(b.initialPeersList.empty());
  EXPECT_TRUE(b.metatrafficUnicastLocatorList.empty());
  EXPECT_EQ(b.discovery_config.leaseDuration_announcementperiod,
            eprosima::fastrtps::Duration_t(1, 0));
}

TEST(LanPeersQos, PeersMakeDiscoveryUnicastToTheOwnAddressAndEachPeer) {
  // The own address (127.0.0.1 for lo) may be in the list too: one list serves every host.
  const fdds::DomainParticipantQos qos =
      ParticipantQosFor(LanOptions({"10.231.0.1", "127.0.0.1", "10.231.0.3"}));
  const auto& b = qos.wire_protocol().builtin;
  EXPECT_EQ(Addresses(b.initialPeersList),
            (std::vector<std::string>{"127.0.0.1", "10.231.0.1", "10.231.0.3"}));
  for (const auto& l : b.initialPeersList) {
    EXPECT_EQ(l.port, 0u) << "a port would stop Fast DDS from trying every participant id";
  }
  EXPECT_EQ(Addresses(b.metatrafficUnicastLocatorList), std::vector<std::string>{"127.0.0.1"});
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
  EXPECT_EQ(UdpWhitelist(qos), std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(b.discovery_config.discoveryProtocol,
            eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE);
  // lan.xml: up to 16 participants per host are found through one address.
  for (const auto& t : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      EXPECT_EQ(t->maxInitialPeersRange, 16u);
    }
  }
}

}  // namespace
}  // namespace mocam::dds
