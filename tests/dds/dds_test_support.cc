#include "tests/dds/dds_test_support.h"

#include <dirent.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace mocam::dds::test {

std::shared_ptr<Participant> LocalParticipant(const std::string& name, int domain) {
  ParticipantOptions options;
  options.profile = Profile::kLocal;
  options.domain_id = domain;
  options.name = name;
  return Participant::Create(options);
}

std::shared_ptr<Participant> ConfinedDdsTest::Make(const std::string& name, int domain) {
  participants_.push_back(LocalParticipant(name, domain));
  return participants_.back();
}

void ConfinedDdsTest::TearDown() {
  for (const std::string& socket : UdpSocketsOf(getpid())) {
    EXPECT_EQ(socket.rfind("127.0.0.1:", 0), 0u) << "UDP socket not on loopback: " << socket;
  }
  const std::set<std::string> used = ShmFilesUsedBy(getpid());
  participants_.clear();
  const std::set<std::string> left = ExistingShmFiles(used);
  for (const std::string& name : left) ADD_FAILURE() << "left in /dev/shm: " << name;
}

core::Scenario RichScenario() {
  core::Scenario s;
  s.version = 1;
  s.name = "rich";
  s.description = "three shadowees, four shadowers, two obstacles; ünïcode too";
  s.source = "/tmp/rich.yaml";
  for (int k = 0; k < 3; ++k) {
    core::Shadowee e;
    e.id = "prey_" + std::to_string(k);
    e.initial_position = {1.0 / 3.0 + k, -0.0 - 2.5 * k};
    e.target = {20.0 + 1e-13 * k, 25.0 - std::nextafter(1.0, 2.0)};
    e.target_radius = 0.5 + 0.125 * k;
    e.gains = {1.0 + k, 0.75, 0.1 * (k + 1), {10.0, 9.5 - k}};
    e.safety_radius = 0.2 * k;
    if (k == 1) e.max_speed = 1.7;
    if (k == 2) {  // a differential drive with every optional key set
      e.kinematics = core::Kinematics::kUnicycle;
      e.unicycle.look_ahead = 0.125;
      e.unicycle.max_turn_rate = 2.5;
      e.unicycle.heading = -0.0;
    }
    s.shadowees.push_back(e);
  }
  for (int j = 0; j < 4; ++j) {
    core::Shadower q;
    q.id = "hunter" + std::to_string(j);
    q.focal_point = {-1.0 * j, 1e-300 * j};
    q.chases = j % 3;
    q.initial_r = 10.0 + std::sqrt(2.0) * j;
    q.initial_theta = std::atan2(1.0, 3.0 + j);
    q.gains = {0.5, 2.0, 0.1 + 0.01 * j, {10.0 + j, 10.0}};
    q.safety_radius = 0.3;
    if (j % 2 == 0) q.max_speed = 2.0 + j;
    if (j == 1) {  // a differential drive with no turn-rate limit and a heading from its input
      q.kinematics = core::Kinematics::kUnicycle;
      q.unicycle.look_ahead = 0.3 / 3.0;
    }
    if (j == 3) {
      q.kinematics = core::Kinematics::kUnicycle;
      q.unicycle.look_ahead = 0.25;
      q.unicycle.heading = std::nextafter(M_PI, 0.0);
    }
    s.shadowers.push_back(q);
  }
  s.obstacles.push_back({"rock", {10.0, 17.0}, 2.0});
  s.obstacles.push_back({"tree", {-5.5, 3.25}, 0.0});
  s.eta = 0.35;
  s.capture_radius = 0.45;
  s.integration.method = core::IntegratorKind::kDopri5;
  s.integration.step_s = 0.002;
  s.integration.t_max_s = 123.456;
  s.integration.record_interval_s = 0.05;
  s.integration.abs_tol = 1e-12;
  s.integration.rel_tol = 3e-11;
  s.integration.stop_when_converged = false;
  s.integration.stall_time_s = 7.25;
  s.integration.stall_speed = 0.003;
  s.integration.stall_L_rate = 2.5e-4;
  s.integration.stop_when_stalled = false;
  return s;
}

std::set<std::string> ShmFilesUsedBy(pid_t pid) {
  std::set<std::string> names;
  const std::string proc = "/proc/" + std::to_string(pid);
  const std::string prefix = "/dev/shm/";
  auto add = [&](const std::string& path) {
    if (path.rfind(prefix, 0) == 0) {
      std::string name = path.substr(prefix.size());
      const std::size_t deleted = name.find(" (deleted)");
      if (deleted != std::string::npos) name.resize(deleted);
      names.insert(name);
    }
  };
  std::ifstream maps(proc + "/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const std::size_t slash = line.find(prefix);
    if (slash != std::string::npos) add(line.substr(slash));
  }
  if (DIR* dir = opendir((proc + "/fd").c_str())) {
    while (dirent* e = readdir(dir)) {
      char target[4096];
      const std::string link = proc + "/fd/" + e->d_name;
      const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
      if (n > 0) add(std::string(target, static_cast<std::size_t>(n)));
    }
    closedir(dir);
  }
  // Companions Fast DDS opens only briefly: the lock file of every segment and port file, and
  // the named semaphore of every port.
  std::set<std::string> companions;
  for (const std::string& n : names) {
    if (n.rfind("fastrtps_", 0) != 0 || n.size() < 3 || n.compare(n.size() - 3, 3, "_el") == 0) {
      continue;
    }
    companions.insert(n + "_el");
    if (n.rfind("fastrtps_port", 0) == 0) companions.insert("sem." + n + "_mutex");
  }
  names.insert(companions.begin(), companions.end());
  return names;
}

std::set<std::string> ExistingShmFiles(const std::set<std::string>& names) {
  std::set<std::string> existing;
  for (const auto& n : names) {
    if (std::ifstream("/dev/shm/" + n).good()) existing.insert(n);
  }
  return existing;
}

std::vector<std::string> UdpSocketsOf(pid_t pid) {
  // Socket inodes of the process.
  std::set<std::string> inodes;
  const std::string fd_dir = "/proc/" + std::to_string(pid) + "/fd";
  if (DIR* dir = opendir(fd_dir.c_str())) {
    while (dirent* e = readdir(dir)) {
      char target[256];
      const std::string link = fd_dir + "/" + e->d_name;
      const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
      if (n <= 0) continue;
      const std::string t(target, static_cast<std::size_t>(n));
      if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
    }
    closedir(dir);
  }
  // /proc/net/udp{,6}: "sl local_address rem_address st tx:rx tr:when retrnsmt uid timeout inode"
  std::vector<std::string> sockets;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream row(line);
      std::string sl, local, remote, st, txrx, trwhen, retr, uid, timeout, inode;
      row >> sl >> local >> remote >> st >> txrx >> trwhen >> retr >> uid >> timeout >> inode;
      if (inodes.count(inode) == 0) continue;
      const std::size_t colon = local.find(':');
      const std::string hex_addr = local.substr(0, colon);
      const unsigned port = static_cast<unsigned>(std::stoul(local.substr(colon + 1), nullptr, 16));
      std::string addr;
      if (hex_addr.size() == 8) {  // IPv4, little-endian hex
        const unsigned long v = std::stoul(hex_addr, nullptr, 16);
        addr = std::to_string(v & 0xff) + "." + std::to_string((v >> 8) & 0xff) + "." +
               std::to_string((v >> 16) & 0xff) + "." + std::to_string((v >> 24) & 0xff);
      } else {
        addr = "[" + hex_addr + "]";
      }
      sockets.push_back(addr + ":" + std::to_string(port));
    }
  }
  return sockets;
}

}  // namespace mocam::dds::test
