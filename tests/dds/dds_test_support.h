#pragma once

/// @file
/// Helpers of the DDS tests: per-test domain ids, confined participants, and inspection of the
/// shared-memory files and UDP sockets a process uses.

#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/dds/participant.h"

namespace mocam::dds::test {

/// Domain ids of tests/dds. docs/DDS.md reserves 150..179 for them; every test has its own,
/// so ctest -j can run them side by side. Never 0.
enum TestDomain : int {
  kDomainParticipantDiscovery = 150,
  kDomainLateJoiner = 152,
  kDomainStateFlow = 153,
  kDomainWrongSender = 154,
  kDomainDuplicateAgent = 155,
  kDomainKillAndRestart = 156,
  kDomainDiscoveryServer = 157,
  kDomainSocketsConfined = 158,
  kDomainStateTopics = 159,
  kDomainStateTopicsRealtime = 160,
  kDomainStatusLateJoiner = 161,
  kDomainTeams = 177,
};

/// A participant of the local (confined) profile in `domain`, named `name`.
std::shared_ptr<Participant> LocalParticipant(const std::string& name, int domain);

/// A scenario with several robots of each kind, obstacles, and values that exercise exact
/// round trips (non-default everywhere, awkward doubles).
core::Scenario RichScenario();

/// Files under /dev/shm that process `pid` has mapped or open (its Fast DDS segments, port
/// files and semaphores), as names relative to /dev/shm.
std::set<std::string> ShmFilesUsedBy(pid_t pid);

/// The subset of `names` that still exists in /dev/shm.
std::set<std::string> ExistingShmFiles(const std::set<std::string>& names);

/// Local "address:port" of every UDP socket (IPv4 and IPv6) process `pid` has open.
std::vector<std::string> UdpSocketsOf(pid_t pid);

/// Base of the DDS tests: participants made with Make() are confined (local profile) and
/// checked at TearDown: every UDP socket of this process is bound to 127.0.0.1, and once the
/// participants are deleted none of the /dev/shm files this process had mapped remain.
/// Endpoints must be locals of the test body (destroyed before TearDown).
class ConfinedDdsTest : public ::testing::Test {
 protected:
  std::shared_ptr<Participant> Make(const std::string& name, int domain);
  void TearDown() override;

  std::vector<std::shared_ptr<Participant>> participants_;
};

/// Milliseconds between two steady-clock instants.
inline double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace mocam::dds::test
