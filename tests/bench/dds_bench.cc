// What the middleware costs a robot team (docs/PERFORMANCE.md):
//
//   dds_bench latency     control-loop latency of mocam's DDS path against a bare Fast DDS
//                         ping-pong with the same payload, QoS and transport, interleaved in
//                         one invocation (shared memory and UDP on loopback; lock-step and
//                         real-time state QoS);
//   dds_bench throughput  lock-step steps per second of `mocam run` against the bound that the
//                         bare round trip, measured before and after the run, sets (and a CPU
//                         bound from the bare CPU cost per delivered sample);
//   dds_bench exchange    the bare lock-step exchange of a scenario's robots: what Fast DDS
//                         alone achieves with the samples, readers and QoS of a lock-step run
//                         (throughput also runs it after each run);
//   dds_bench cpu         mocam's own per-sample code at robot B, on one thread, without DDS;
//   dds_bench delivery    CPU per delivered sample of bare Fast DDS, one writer to several
//                         reader processes of this host: the shared-memory transport against
//                         data-sharing, alternating in one invocation.
//
// Paths of the latency benchmark: bare (B echoes in the listener), mocam (below), handoff
// (bare, but B echoes from its own thread: the hand-off alone) and inbox (mocam's code, but B
// hands each sample to its own thread through services::Inbox, as agents did before they
// handled samples in the reader's callback), and alternate (bare and mocam in the same two
// processes, bare on --domain and mocam on --domain + 1, robot A's two pings taking turns sample
// by sample: both paths see the same processes, cores and load). Per round the p50 ratios are
// also paired (each path against the bare ping-pong of the same round, or of the same processes),
// and for mocam and inbox robot B's own time from taking a sample to its velocity is reported.
// docs/PERFORMANCE.md has the figures.
//
// Every ping-pong runs as two processes (this binary re-executed with `child`), as robots do.
// Robot A (the scenario's first shadowee) publishes a state; robot B (its shadower) takes it,
// and either echoes it at once (bare) or goes the way `mocam agent` goes (mocam): in the
// services::StateReaders callback (a Fast DDS thread, under a lock) FromMessage →
// StateFilter::Admit → dds::ToRobotSample → runtime::RealtimeAgent::Step (the share of (6) and
// the plant) → services::StateWriter::Publish. A takes B's state through services::Inbox to its
// own thread (as bare A wakes its own thread) and sends the next one.
// Latency = time from A starting to publish sample i to B having the velocity computed from it
// (the clocks are the same CLOCK_MONOTONIC: both processes run on this host); the round trip is
// A's publication to A's admission of B's answer.
//
// Network rule: every participant is confined to this host. The mocam path creates its
// participants through services::MakeParticipant with the `local` profile (for the UDP row, a
// copy of the built-in local profile without the shared-memory transport, loaded through
// MOCAM_DDS_PROFILES_DIR and checked by Participant::Create like any other); the bare path
// builds the same transports by hand and checks them with dds::ConfinementViolations before it
// creates anything. Every child checks at exit that each of its UDP sockets is bound to
// 127.0.0.1, and the driver reports the packets eth0 sent while it ran.

#include <dirent.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/core/index.h"
#include "common/core/lyapunov.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_loader.h"
#include "common/core/state.h"
#include "common/dds/conversions.h"
#include "common/dds/embedded_profiles.h"
#include "common/dds/identity.h"
#include "common/dds/message_types.h"
#include "common/dds/participant.h"
#include "common/dds/qos.h"
#include "common/dds/run_settings.h"
#include "common/dds/topics.h"
#include "common/runtime/lockstep_agent.h"
#include "common/runtime/plant.h"
#include "common/runtime/realtime_agent.h"
#include "idl/mocamPubSubTypes.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/state_readers.h"
#include "services/dds/state_writer.h"
#include "tests/bench/spawn.h"

#ifndef MOCAM_SOURCE_DIR
#define MOCAM_SOURCE_DIR "."
#endif

namespace mocam::bench {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

constexpr std::uint64_t kRunId = 0x5EBE7C4A11ull;
/// Scenario time per control step of the agents in a ping-pong: small, so that 10^4 steps stay
/// near the scenario's initial state (inside D, far from convergence).
constexpr double kStepS = 1e-4;
/// A ping without its answer after this long fails the run.
constexpr std::chrono::seconds kAnswerTimeout{10};

// steady_clock is CLOCK_MONOTONIC on Linux: one clock for every process of this host.
std::int64_t Ns(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

std::int64_t NowNs() { return Ns(Clock::now()); }

// When the Reader took the sample of a StateArrival (SampleMeta::received), as NowNs.
std::int64_t TakenNs(const services::InboxEvent& e) {
  const auto* a = std::get_if<services::StateArrival>(&e);
  return a == nullptr ? 0 : Ns(a->meta.received);
}

// --- configuration ---------------------------------------------------------------------------

struct ChildOptions {
  std::string role;       // ping (robot A) | echo (robot B)
  std::string path;       // bare | mocam
  std::string transport;  // shm | udp
  std::string qos;        // lockstep | realtime
  int domain = 211;
  int count = 0;
  std::string out;
  std::string scenario;
  std::string profiles_dir;  // mocam + udp: MOCAM_DDS_PROFILES_DIR
};

dds::RunSettings RunFor(const std::string& qos) {
  dds::RunSettings run;
  run.run_id = kRunId;
  run.mode = qos == "lockstep" ? dds::RunMode::kLockstep : dds::RunMode::kRealtime;
  run.stale_timeout = std::chrono::milliseconds(500);
  return run;
}

// The state QoS the services use for a run of this mode (lock-step: keep last 1024; real
// time: keep last 32; both reliable, transient local, liveliness 500 ms, deadline), with
// data-sharing as a participant with `data_sharing` would use it (dds::LimitDataSharing; bare
// participants are not dds::Participant, so the bench applies it).
dds::TopicQos StateQos(const std::string& qos, bool data_sharing = false,
                       dds::StateReaderUse use = dds::StateReaderUse::kWatch) {
  dds::TopicQos q = dds::StateQosForRun(RunFor(qos), use);
  q.writer = dds::LimitDataSharing(q.writer, data_sharing);
  q.reader = dds::LimitDataSharing(q.reader, data_sharing);
  return q;
}

// The participant QoS of the bare baseline: the transports and discovery of mocam's `local`
// profile built by hand (UDPv4 whitelisted to 127.0.0.1 [+ shared memory], builtin transports
// off, unicast discovery on loopback: metatraffic locator and initial peer 127.0.0.1, no
// multicast locator), so that only mocam's own code differs between the two paths.
fdds::DomainParticipantQos BareParticipantQos(bool shm, const std::string& name) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  if (shm) {
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = 120;
  udp->sendBufferSize = udp->receiveBufferSize = 4194304;  // as deploy/profiles/local.xml
  qos.transport().user_transports.push_back(udp);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = frtps::DiscoveryProtocol_t::SIMPLE;
  builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(3, 0);
  builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
  builtin.discovery_config.initial_announcements.count = 5;
  builtin.discovery_config.initial_announcements.period =
      eprosima::fastrtps::Duration_t(0, 100000000u);
  frtps::Locator_t loopback;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, "127.0.0.1");
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(loopback);
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(loopback);
  builtin.mutation_tries = 200;
  return qos;
}

// The built-in local profile without the shared-memory transport in its participant's
// userTransports: UDP on 127.0.0.1 only, everything else as `local`.
std::string UdpOnlyLocalProfile() {
  std::string xml = dds::internal::k_local_xml;
  const std::string shm_ref = "<transport_id>mocam.local.shm</transport_id>";
  const std::size_t user = xml.find("<userTransports>");
  const std::size_t at = user == std::string::npos ? user : xml.find(shm_ref, user);
  if (at == std::string::npos) throw std::runtime_error("unexpected built-in local profile");
  xml.erase(at, shm_ref.size());
  return xml;
}

// --- the checks of the network rule ----------------------------------------------------------

std::uint64_t ReadCounter(const std::string& iface, const std::string& counter) {
  std::ifstream in("/sys/class/net/" + iface + "/statistics/" + counter);
  std::uint64_t v = 0;
  in >> v;
  return v;
}

// UDP sockets of this process not bound to 127.0.0.1 (from /proc/net/udp{,6}), as text.
std::vector<std::string> NonLoopbackSockets() {
  std::set<std::string> inodes;
  if (DIR* d = opendir("/proc/self/fd")) {
    while (dirent* e = readdir(d)) {
      char target[256];
      const std::string link = std::string("/proc/self/fd/") + e->d_name;
      const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
      if (n <= 0) continue;
      target[n] = '\0';
      const std::string t(target);
      if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
    }
    closedir(d);
  }
  std::vector<std::string> bad;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::vector<std::string> f;
      std::string x;
      while (fields >> x) f.push_back(x);
      if (f.size() < 10 || inodes.count(f[9]) == 0) continue;
      const std::string local = f[1].substr(0, f[1].find(':'));
      if (local != "0100007F") bad.push_back(std::string(table) + " " + f[1]);
    }
  }
  return bad;
}

// --- children: one robot of a ping-pong ------------------------------------------------------

struct ChildResult {
  std::vector<std::int64_t> t0;  // ping: start of publication of sample i
  std::vector<std::int64_t> t1;  // echo: sample i taken (bare) / velocity computed (mocam)
  std::vector<std::int64_t> t2;  // ping: answer to sample i taken / admitted
  std::vector<std::int64_t> tk;  // echo, mocam and inbox paths: sample i taken (Reader::TakeOne)
  std::uint64_t rejected = 0;
  double cpu_s = 0;  // CPU time (all threads) from matched to the last sample
  std::vector<std::string> bad_sockets;
};

double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

void WriteChildResult(const std::string& path, const ChildResult& r) {
  json j;
  j["t0"] = r.t0;
  j["t1"] = r.t1;
  j["t2"] = r.t2;
  j["tk"] = r.tk;
  j["rejected"] = r.rejected;
  j["cpu_s"] = r.cpu_s;
  j["bad_sockets"] = r.bad_sockets;
  std::ofstream(path) << j.dump();
}

// A representative state sample of the scenario's first shadowee, filled as StateWriter fills
// it (same strings, hence the same serialized size).
msg::RobotState BarePayload(const core::Scenario& scenario) {
  dds::RobotStateSample s;
  s.robot_id = scenario.shadowees[0].id;
  s.role = dds::RobotRole::kShadowee;
  s.run_id = kRunId;
  s.incarnation = 0x1234567890ull;
  s.position = scenario.shadowees[0].initial_position;
  s.stage = dds::kStageCommitted;
  return dds::ToMessage(s);
}

class BareReaderListener : public fdds::DataReaderListener {
 public:
  std::function<void(msg::RobotState&)> on_sample;
  std::atomic<int> matched{0};
  // The sample is local, as in dds::Reader: every transport receives on a thread of its own,
  // and nothing in Fast DDS promises that one reader's listener never runs on two at once.
  void on_data_available(fdds::DataReader* reader) override {
    msg::RobotState sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample(sample);
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    matched.store(s.current_count);
  }
};

class BareWriterListener : public fdds::DataWriterListener {
 public:
  std::atomic<int> matched{0};
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    matched.store(s.current_count);
  }
};

bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// The `alternate` path: the bare and the mocam ping-pong run in the same two processes (on
// different domains, each on its own thread), and robot A's two pings take turns sample by
// sample, so the two paths see the same processes, cores and moments of the machine's load.
// Baton: whose turn it is to publish (0 bare, 1 mocam); only in an alternate ping process.
class Baton {
 public:
  bool Take(int me) {
    std::unique_lock<std::mutex> lock(mutex_);
    // The other ping may still be matching (up to 30 s) or waiting for its answer.
    return cv_.wait_for(lock, std::chrono::seconds(30) + kAnswerTimeout,
                        [&] { return turn_ == me; });
  }
  void Pass(int me) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      turn_ = 1 - me;
    }
    cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int turn_ = 0;
};
Baton* g_baton = nullptr;

/// A bare participant with `pqos` on `domain`, once ConfinementViolations has found it confined
/// to loopback and shared memory. Null with the child's exit status in `*status`: 2 not confined,
/// 3 not created.
fdds::DomainParticipant* CreateBareParticipant(const fdds::DomainParticipantQos& pqos, int domain,
                                               int* status) {
  const std::vector<std::string> violations = dds::ConfinementViolations(pqos);
  if (!violations.empty()) {
    for (const auto& v : violations) std::cerr << "bare participant not confined: " << v << "\n";
    *status = 2;
    return nullptr;
  }
  fdds::DomainParticipant* p = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(domain), pqos, nullptr, fdds::StatusMask::none());
  if (p == nullptr) *status = 3;
  return p;
}

// Alternate path: set once the bare participant exists, so that the process creates its two
// participants one after the other (created at the same time on two threads, UDP runs
// sometimes never matched their bare participants: 3 of 80 runs).
std::promise<void>* g_bare_created = nullptr;

int RunBareChild(const ChildOptions& o, const core::Scenario& scenario, ChildResult* result) {
  const bool ping = o.role == "ping";
  const fdds::DomainParticipantQos pqos =
      BareParticipantQos(o.transport == "shm", std::string("mocam-bench/bare/") + o.role);
  const dds::TopicQos qos = StateQos(o.qos);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  int create_status = 0;
  fdds::DomainParticipant* p = CreateBareParticipant(pqos, o.domain, &create_status);
  if (g_bare_created != nullptr && create_status != 2)
    g_bare_created->set_value();  // tried to create
  if (p == nullptr) return create_status;
  fdds::TypeSupport type(new msg::RobotStatePubSubType());
  type.register_type(p);
  const std::string a_topic = dds::RobotStateTopic(scenario.shadowees[0].id);
  const std::string b_topic = dds::RobotStateTopic(scenario.shadowers[0].id);
  fdds::Topic* out_topic =
      p->create_topic(ping ? a_topic : b_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* in_topic =
      p->create_topic(ping ? b_topic : a_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  BareWriterListener wl;
  BareReaderListener rl;
  fdds::DataWriter* writer =
      pub->create_datawriter(out_topic, qos.writer, &wl, fdds::StatusMask::all());

  const int n = o.count;
  const bool handoff = o.path == "handoff";
  std::mutex mutex;
  std::condition_variable cv;
  std::uint64_t last = 0;
  int echoed = 0;
  std::deque<msg::RobotState> queue;
  if (ping) {
    result->t0.assign(core::Idx(n + 1), 0);
    result->t2.assign(core::Idx(n + 1), 0);
    rl.on_sample = [&](msg::RobotState& m) {
      const std::uint64_t seq = m.sequence_number();
      if (seq >= 1 && seq <= static_cast<std::uint64_t>(n)) result->t2[seq] = NowNs();
      {
        std::lock_guard<std::mutex> lock(mutex);
        last = seq;
      }
      cv.notify_one();
    };
  } else if (!handoff) {
    result->t1.assign(core::Idx(n + 1), 0);
    rl.on_sample = [&](msg::RobotState& m) {
      const std::uint64_t seq = m.sequence_number();
      if (seq >= 1 && seq <= static_cast<std::uint64_t>(n)) result->t1[seq] = NowNs();
      writer->write(&m);  // the raw sample, back
      bool all = false;
      {
        std::lock_guard<std::mutex> lock(mutex);
        all = ++echoed >= n;
      }
      if (all) cv.notify_one();  // the main thread only waits for the end
    };
  } else {
    // As bare, but the listener only queues the sample and the main thread echoes it: the
    // thread hand-off that mocam's services make (Inbox), without any of mocam's code.
    result->t1.assign(core::Idx(n + 1), 0);
    rl.on_sample = [&](msg::RobotState& m) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        queue.push_back(m);
      }
      cv.notify_one();
    };
  }
  fdds::DataReader* reader =
      sub->create_datareader(in_topic, qos.reader, &rl, fdds::StatusMask::all());
  if (writer == nullptr || reader == nullptr) return 3;

  int status = 0;
  if (!WaitUntil(
          [&] {
            const bool matched = wl.matched.load() > 0 && rl.matched.load() > 0;
            if (matched) result->cpu_s = -ProcessCpuSeconds();
            return matched;
          },
          std::chrono::seconds(30))) {
    std::cerr << "bare " << o.role << ": not matched within 30 s\n";
    status = 3;
  } else if (ping) {
    msg::RobotState m = BarePayload(scenario);
    for (int i = 1; i <= n && status == 0; ++i) {
      if (g_baton != nullptr && !g_baton->Take(0)) {
        std::cerr << "bare ping: the mocam ping did not pass the turn (sample " << i << ")\n";
        status = 3;
        break;
      }
      m.sequence_number(static_cast<std::uint64_t>(i));
      m.t(kStepS * i);
      result->t0[core::Idx(i)] = NowNs();
      writer->write(&m);
      std::unique_lock<std::mutex> lock(mutex);
      if (!cv.wait_for(lock, kAnswerTimeout,
                       [&] { return last >= static_cast<std::uint64_t>(i); })) {
        std::cerr << "bare ping: no answer to sample " << i << "\n";
        status = 3;
      }
      lock.unlock();
      if (g_baton != nullptr) g_baton->Pass(0);
    }
  } else if (handoff) {
    const auto end = Clock::now() + std::chrono::seconds(30) + n * std::chrono::milliseconds(5);
    std::unique_lock<std::mutex> lock(mutex);
    while (echoed < n && status == 0) {
      if (!cv.wait_until(lock, end, [&] { return !queue.empty(); })) {
        std::cerr << "handoff echo: " << echoed << " of " << n << " samples\n";
        status = 3;
        break;
      }
      msg::RobotState m = std::move(queue.front());
      queue.pop_front();
      lock.unlock();
      const std::uint64_t seq = m.sequence_number();
      if (seq >= 1 && seq <= static_cast<std::uint64_t>(n)) result->t1[seq] = NowNs();
      writer->write(&m);
      lock.lock();
      ++echoed;
    }
  } else {
    std::unique_lock<std::mutex> lock(mutex);
    const auto end = Clock::now() + std::chrono::seconds(30) + n * std::chrono::milliseconds(5);
    if (!cv.wait_until(lock, end, [&] { return echoed >= n; })) {
      std::cerr << "bare echo: " << echoed << " of " << n << " samples\n";
      status = 3;
    }
  }
  result->cpu_s += ProcessCpuSeconds();
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  result->bad_sockets = NonLoopbackSockets();
  p->delete_contained_entities();
  factory->delete_participant(p);
  return status;
}

int RunMocamChild(const ChildOptions& o, const core::Scenario& scenario, ChildResult* result) {
  if (!o.profiles_dir.empty()) setenv("MOCAM_DDS_PROFILES_DIR", o.profiles_dir.c_str(), 1);
  const bool ping = o.role == "ping";
  const dds::RunSettings run = RunFor(o.qos);
  const bool lockstep = run.mode == dds::RunMode::kLockstep;
  const int me = ping ? 0 : scenario.num_shadowees();  // A: first shadowee; B: its shadower
  const int peer = ping ? scenario.num_shadowees() : 0;
  const std::vector<std::string> ids = core::RobotIds(scenario);

  services::DdsCliOptions cli;
  cli.profile = "local";
  cli.domain = o.domain;
  auto participant = services::MakeParticipant(cli, dds::AgentParticipantName(ids[core::Idx(me)]));
  const dds::TopicQos qos = dds::StateQosForRun(run);
  services::Inbox inbox;
  int status = 0;
  {
    services::StateWriter writer(participant, scenario, me, run.run_id, qos, lockstep);
    // B in the "mocam" path runs mocam's code in the StateReaders callback (a Fast DDS
    // thread), as `mocam agent` does; in the "inbox" path it hands each sample to its own
    // thread through the Inbox first.
    const bool in_callback = o.path == "mocam" && !ping;
    dds::StateFilter filter(scenario, {run.run_id, run.stale_timeout, {}});
    const core::LyapunovFunction L(scenario);
    std::vector<core::Vec2> z;
    core::RobotPositions(scenario, core::InitialState(scenario), &z);
    runtime::SimulatedPlant plant(z[core::Idx(me)]);
    const double stale_s = std::chrono::duration<double>(run.stale_timeout).count();
    runtime::RealtimeAgent agent(L, me, &plant, stale_s, 1.0);

    std::optional<runtime::RobotSample> latest;
    Clock::time_point latest_received{};
    Clock::time_point now{};
    const auto lookup = [&](int robot) -> std::optional<runtime::PeerState> {
      if (robot != peer || !latest) return std::nullopt;
      return runtime::PeerState{*latest,
                                std::chrono::duration<double>(now - latest_received).count()};
    };
    // One state arrival as the agent service handles it; returns the sequence number of an
    // admitted sample, 0 otherwise.
    const auto handle_state = [&](const msg::RobotState& data, dds::SampleMeta& meta,
                                  const std::string& topic_robot_id) -> std::uint64_t {
      const dds::RobotStateSample wire = dds::FromMessage(data);
      const dds::Admission verdict =
          filter.Admit(wire, dds::ToOrigin(std::move(meta), topic_robot_id));
      if (!verdict.accepted()) {
        ++result->rejected;
        return 0;
      }
      latest = dds::ToRobotSample(data, core::RobotIndex(scenario, wire.robot_id));
      latest_received = meta.received;
      return wire.sequence_number;
    };
    const auto handle = [&](services::InboxEvent& event) -> std::uint64_t {
      if (auto* lost = std::get_if<services::WriterLost>(&event)) {
        filter.OnWriterLost(lost->writer);
        return 0;
      }
      auto* a = std::get_if<services::StateArrival>(&event);
      return a == nullptr ? 0 : handle_state(a->data, a->meta, a->topic_robot_id);
    };
    const auto publish = [&](const runtime::RealtimeAgent::Tick& tick) {
      writer.Publish(tick.sample, tick.holding ? dds::Health::kHoldingStale : dds::Health::kOk,
                     tick.reason);
    };

    const int n = o.count;
    double t_s = 0.0;
    std::vector<services::InboxEvent> events;
    std::mutex callback_mutex;
    std::condition_variable callback_cv;
    int callback_processed = 0;
    services::StateSink to_inbox = [&inbox](services::InboxEvent e) { inbox.Push(std::move(e)); };
    services::StateSink arrivals = to_inbox;
    if (in_callback) {
      result->t1.assign(core::Idx(n + 1), 0);
      result->tk.assign(core::Idx(n + 1), 0);
      arrivals = [&](services::InboxEvent&& e) {
        std::lock_guard<std::mutex> lock(callback_mutex);
        const std::uint64_t seq = handle(e);
        if (seq == 0) return;
        t_s += kStepS;
        now = Clock::now();
        const runtime::RealtimeAgent::Tick tick = agent.Step(lookup, t_s, kStepS);
        if (seq <= static_cast<std::uint64_t>(n)) {
          result->t1[seq] = NowNs();
          result->tk[seq] = TakenNs(e);
        }
        publish(tick);
        if (++callback_processed >= n) callback_cv.notify_one();
      };
    }
    auto readers = std::make_unique<services::StateReaders>(
        participant, scenario, std::vector<int>{peer}, qos, arrivals, to_inbox);
    if (!WaitUntil(
            [&] {
              const bool matched = readers->AllMatched() && writer.matched() > 0;
              if (matched) result->cpu_s = -ProcessCpuSeconds();
              return matched;
            },
            std::chrono::seconds(30))) {
      std::cerr << "mocam " << o.role << ": not matched within 30 s\n";
      status = 3;
    } else if (ping) {
      result->t0.assign(core::Idx(n + 1), 0);
      result->t2.assign(core::Idx(n + 1), 0);
      for (int i = 1; i <= n && status == 0; ++i) {
        if (g_baton != nullptr && !g_baton->Take(1)) {
          std::cerr << "mocam ping: the bare ping did not pass the turn (sample " << i << ")\n";
          status = 3;
          break;
        }
        t_s += kStepS;
        now = Clock::now();
        const runtime::RealtimeAgent::Tick tick = agent.Step(lookup, t_s, kStepS);
        result->t0[core::Idx(i)] = NowNs();
        publish(tick);
        bool answered = false;
        const auto give_up = Clock::now() + kAnswerTimeout;
        while (!answered && status == 0) {
          inbox.WaitAndDrain(Clock::now() + std::chrono::milliseconds(100), &events);
          for (services::InboxEvent& e : events) {
            if (handle(e) == static_cast<std::uint64_t>(i)) {
              result->t2[core::Idx(i)] = NowNs();
              answered = true;
            }
          }
          events.clear();
          if (!answered && Clock::now() > give_up) {
            std::cerr << "mocam ping: no answer to sample " << i << " (rejected "
                      << result->rejected << ")\n";
            status = 3;
          }
        }
        if (g_baton != nullptr) g_baton->Pass(1);
      }
    } else if (in_callback) {
      std::unique_lock<std::mutex> lock(callback_mutex);
      const auto give_up =
          Clock::now() + std::chrono::seconds(30) + n * std::chrono::milliseconds(5);
      if (!callback_cv.wait_until(lock, give_up, [&] { return callback_processed >= n; })) {
        std::cerr << "mocam echo: " << callback_processed << " of " << n << " samples (rejected "
                  << result->rejected << ")\n";
        status = 3;
      }
    } else {
      result->t1.assign(core::Idx(n + 1), 0);
      result->tk.assign(core::Idx(n + 1), 0);
      int processed = 0;
      const auto give_up =
          Clock::now() + std::chrono::seconds(30) + n * std::chrono::milliseconds(5);
      while (processed < n && status == 0) {
        inbox.WaitAndDrain(Clock::now() + std::chrono::milliseconds(100), &events);
        for (services::InboxEvent& e : events) {
          const std::uint64_t seq = handle(e);
          if (seq == 0) continue;
          t_s += kStepS;
          now = Clock::now();
          const runtime::RealtimeAgent::Tick tick = agent.Step(lookup, t_s, kStepS);
          if (seq <= static_cast<std::uint64_t>(n)) {
            result->t1[seq] = NowNs();
            result->tk[seq] = TakenNs(e);
          }
          publish(tick);
          ++processed;
        }
        events.clear();
        if (processed < n && Clock::now() > give_up) {
          std::cerr << "inbox echo: " << processed << " of " << n << " samples (rejected "
                    << result->rejected << ")\n";
          status = 3;
        }
      }
    }
    result->cpu_s += ProcessCpuSeconds();
    writer.WaitForAcknowledgments(std::chrono::seconds(2));
    result->bad_sockets = NonLoopbackSockets();
    readers.reset();  // its callback uses everything above
  }
  return status;
}

int RunOneChild(const ChildOptions& o);

// Both ping-pongs of the alternate path in this process: bare on o.domain, mocam on o.domain + 1.
int RunAlternateChild(const ChildOptions& o) {
  ChildOptions bare = o, mocam = o;
  bare.path = "bare";
  bare.out = o.out + ".bare";
  mocam.path = "mocam";
  mocam.domain = o.domain + 1;
  mocam.out = o.out + ".mocam";
  Baton baton;
  if (o.role == "ping") g_baton = &baton;
  std::promise<void> bare_created;
  g_bare_created = &bare_created;
  int bare_status = 3;
  std::thread bare_thread([&] { bare_status = RunOneChild(bare); });
  bare_created.get_future().wait_for(std::chrono::seconds(30));
  const int mocam_status = RunOneChild(mocam);
  bare_thread.join();
  g_baton = nullptr;
  g_bare_created = nullptr;
  return std::max(bare_status, mocam_status);
}

int RunChild(const ChildOptions& o) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  return o.path == "alternate" ? RunAlternateChild(o) : RunOneChild(o);
}

int RunOneChild(const ChildOptions& o) {
  ChildResult result;
  int status = 3;
  try {
    const core::Scenario scenario = core::LoadScenarioFile(o.scenario);
    status = o.path == "mocam" || o.path == "inbox" ? RunMocamChild(o, scenario, &result)
                                                    : RunBareChild(o, scenario, &result);
  } catch (const std::exception& e) {
    std::cerr << "dds_bench child " << o.role << "/" << o.path << ": " << e.what() << "\n";
    status = 3;
  }
  for (const auto& s : result.bad_sockets) std::cerr << "NOT ON LOOPBACK: " << s << "\n";
  if (!result.bad_sockets.empty() && status == 0) status = 4;
  WriteChildResult(o.out, result);
  return status;
}

// --- the driver: pairs of children -----------------------------------------------------------

struct Percentiles {
  double p50 = 0, p99 = 0, p999 = 0, max = 0;
  std::size_t n = 0;
};

Percentiles Summarize(std::vector<double> v) {
  Percentiles p;
  p.n = v.size();
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {  // nearest rank
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
  };
  p.p50 = at(0.50);
  p.p99 = at(0.99);
  p.p999 = at(0.999);
  p.max = v.back();
  return p;
}

json ToJson(const Percentiles& p) {
  return json{{"p50_us", p.p50},
              {"p99_us", p.p99},
              {"p999_us", p.p999},
              {"max_us", p.max},
              {"samples", p.n}};
}

struct Driver {
  std::string self;  // this binary
  std::string scenario;
  std::string workdir;  // temporary files
  std::string udp_profiles_dir;
  bool killed_any = false;

  pid_t Spawn(const std::vector<std::string>& args) const {
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      std::perror("execv");
      _exit(127);
    }
    return pid;
  }

  // Waits for `pids` until `deadline`; kills (by PID) whatever is left then. Statuses in order.
  std::vector<int> WaitAll(const std::vector<pid_t>& pids, Clock::time_point deadline) {
    std::vector<int> status(pids.size(), -1);
    std::vector<bool> done(pids.size(), false);
    for (;;) {
      bool all = true;
      for (std::size_t i = 0; i < pids.size(); ++i) {
        if (done[i]) continue;
        int s = 0;
        const pid_t r = waitpid(pids[i], &s, WNOHANG);
        if (r == pids[i]) {
          done[i] = true;
          status[i] = WIFEXITED(s) ? WEXITSTATUS(s) : 128 + WTERMSIG(s);
        } else {
          all = false;
        }
      }
      if (all) return status;
      if (Clock::now() > deadline) {
        for (std::size_t i = 0; i < pids.size(); ++i) {
          if (done[i]) continue;
          std::cerr << "dds_bench: killing child " << pids[i] << " (timeout)\n";
          kill(pids[i], SIGKILL);
          int s = 0;
          waitpid(pids[i], &s, 0);
          status[i] = 128 + SIGKILL;
          killed_any = true;
        }
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  struct PairResult {
    bool ok = false;
    std::vector<double> oneway_us, rtt_us;
    std::vector<double> code_us;  // mocam, inbox: at B, from taking sample i to its velocity
    std::uint64_t lo_packets = 0;
    std::uint64_t rejected = 0;
    double seconds = 0;
    double cpu_us_per_exchange = 0;  // both processes, per ping + answer
    /// Path `alternate`: the bare ping-pong of the same processes (this result is the mocam one).
    std::shared_ptr<PairResult> alternate_bare;
  };

  // One ping-pong of `count` samples; the first `warmup` are dropped.
  PairResult RunPair(const std::string& path, const std::string& transport, const std::string& qos,
                     int domain, int count, int warmup) {
    PairResult r;
    const std::string a_out = workdir + "/a.json", b_out = workdir + "/b.json";
    for (const std::string suffix : {"", ".bare", ".mocam"}) {
      std::remove((a_out + suffix).c_str());
      std::remove((b_out + suffix).c_str());
    }
    const auto args = [&](const std::string& role, const std::string& out) {
      std::vector<std::string> a = {self,          "child",
                                    "--role",      role,
                                    "--path",      path,
                                    "--transport", transport,
                                    "--qos",       qos,
                                    "--domain",    std::to_string(domain),
                                    "--count",     std::to_string(count),
                                    "--out",       out,
                                    "--scenario",  scenario};
      if ((path == "mocam" || path == "inbox" || path == "alternate") && transport == "udp") {
        a.push_back("--profiles-dir");
        a.push_back(udp_profiles_dir);
      }
      return a;
    };
    const std::uint64_t lo0 = ReadCounter("lo", "tx_packets");
    const auto start = Clock::now();
    const pid_t b = Spawn(args("echo", b_out));
    const pid_t a = Spawn(args("ping", a_out));
    const auto deadline = start + std::chrono::seconds(60) + count * std::chrono::milliseconds(5);
    const std::vector<int> st = WaitAll({a, b}, deadline);
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.lo_packets = ReadCounter("lo", "tx_packets") - lo0;
    if (st[0] != 0 || st[1] != 0) {
      std::cerr << "dds_bench: " << path << "/" << transport << "/" << qos
                << " ping-pong failed (ping exit " << st[0] << ", echo exit " << st[1] << ")\n";
      return r;
    }
    if (path == "alternate") {
      r.alternate_bare = std::make_shared<PairResult>();
      r.ok = Parse(a_out + ".bare", b_out + ".bare", count, warmup, r.alternate_bare.get()) &&
             Parse(a_out + ".mocam", b_out + ".mocam", count, warmup, &r);
      // The two ping-pongs share the processes: their CPU time is not separable.
      r.cpu_us_per_exchange = r.alternate_bare->cpu_us_per_exchange = 0;
      r.alternate_bare->seconds = r.seconds;
      r.alternate_bare->lo_packets = r.lo_packets;
      return r;
    }
    r.ok = Parse(a_out, b_out, count, warmup, &r);
    return r;
  }

  // Reads one ping-pong's outputs (robot A's, robot B's) into `r`; false if unusable.
  static bool Parse(const std::string& a_out, const std::string& b_out, int count, int warmup,
                    PairResult* r) {
    try {
      json ja, jb;
      std::ifstream(a_out) >> ja;
      std::ifstream(b_out) >> jb;
      const auto t0 = ja["t0"].get<std::vector<std::int64_t>>();
      const auto t2 = ja["t2"].get<std::vector<std::int64_t>>();
      const auto t1 = jb["t1"].get<std::vector<std::int64_t>>();
      const auto tk = jb["tk"].get<std::vector<std::int64_t>>();
      r->rejected = ja["rejected"].get<std::uint64_t>() + jb["rejected"].get<std::uint64_t>();
      r->cpu_us_per_exchange =
          (ja["cpu_s"].get<double>() + jb["cpu_s"].get<double>()) * 1e6 / count;
      for (int i = warmup + 1; i <= count; ++i) {
        const std::size_t k = core::Idx(i);
        if (k >= t0.size() || k >= t1.size() || k >= t2.size()) break;
        if (t0[k] == 0 || t1[k] == 0 || t2[k] == 0) continue;
        r->oneway_us.push_back(static_cast<double>(t1[k] - t0[k]) / 1e3);
        r->rtt_us.push_back(static_cast<double>(t2[k] - t0[k]) / 1e3);
        if (k < tk.size() && tk[k] != 0) {
          r->code_us.push_back(static_cast<double>(t1[k] - tk[k]) / 1e3);
        }
      }
      return !r->oneway_us.empty();
    } catch (const std::exception& e) {
      std::cerr << "dds_bench: bad child output: " << e.what() << "\n";
      return false;
    }
  }

  void CleanShmIfKilled() {
    if (!killed_any) return;
    std::cerr << "dds_bench: a child was killed; running `fastdds shm clean`\n";
    if (std::system("fastdds shm clean") != 0) std::cerr << "fastdds shm clean failed\n";
    killed_any = false;
  }
};

std::string MakeWorkdir() {
  char tmpl[] = "/tmp/mocam-dds-bench-XXXXXX";
  if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

std::string SelfPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  buf[n] = '\0';
  return buf;
}

Driver MakeDriver(const std::string& scenario) {
  Driver d;
  d.self = SelfPath();
  d.scenario = scenario;
  d.workdir = MakeWorkdir();
  d.udp_profiles_dir = d.workdir + "/udp-profile";
  mkdir(d.udp_profiles_dir.c_str(), 0755);
  std::ofstream(d.udp_profiles_dir + "/local.xml") << UdpOnlyLocalProfile();
  return d;
}

void RemoveWorkdir(const Driver& d) {
  for (const std::string f : {"/a.json", "/b.json", "/a.json.bare", "/b.json.bare", "/a.json.mocam",
                              "/b.json.mocam", "/udp-profile/local.xml"}) {
    std::remove((d.workdir + f).c_str());
  }
  rmdir(d.udp_profiles_dir.c_str());
  rmdir(d.workdir.c_str());
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// --- dds_bench latency -----------------------------------------------------------------------

struct LatencyOptions {
  int samples = 10000;  // per (transport, qos, path), after warm-up
  int rounds = 4;       // bare and mocam alternate this many times per configuration
  int warmup = 500;     // per child pair
  int domain = 211;
  std::vector<std::string> transports{"shm", "udp"};
  std::vector<std::string> qos{"lockstep", "realtime"};
  std::string scenario = std::string(MOCAM_SOURCE_DIR) + "/deploy/scenarios/paper-scenario-1.yaml";
  std::string json_out;
  bool alternate = true;  // also the alternate path (bare and mocam in the same processes)
};

int RunLatency(const LatencyOptions& o) {
  Driver d = MakeDriver(o.scenario);
  const std::uint64_t eth0 = ReadCounter("eth0", "tx_packets");
  const auto start = Clock::now();
  struct Acc {
    std::vector<double> oneway, rtt, code;
    std::map<int, double> round_p50;  // one-way p50 of each round's run
    std::uint64_t lo_packets = 0, exchanges = 0, rejected = 0;
    int runs = 0, failed = 0;
    double cpu_us_per_exchange_sum = 0;
  };
  std::map<std::string, Acc> acc;  // key transport/qos/path
  const std::vector<std::string> paths{"bare", "handoff", "mocam", "inbox"};
  // Run as one more path of the rotation; its results are kept as "alternate-bare" and
  // "alternate-mocam".
  std::vector<std::string> runs = paths;
  if (o.alternate) runs.push_back("alternate");
  const int per_round = (o.samples + o.rounds - 1) / o.rounds;
  for (int round = 0; round < o.rounds; ++round) {
    for (const std::string& t : o.transports) {
      for (const std::string& q : o.qos) {
        // Rotate the order of the paths from round to round: a drift of the machine's load
        // then falls on every path alike.
        for (std::size_t k = 0; k < runs.size(); ++k) {
          const std::string& path = runs[(k + core::Idx(round)) % runs.size()];
          std::cerr << "latency: round " << round + 1 << "/" << o.rounds << " " << t << " " << q
                    << " " << path << " ..." << std::flush;
          Driver::PairResult r = d.RunPair(path, t, q, o.domain, per_round + o.warmup, o.warmup);
          d.CleanShmIfKilled();
          std::vector<std::pair<std::string, const Driver::PairResult*>> parts{{path, &r}};
          if (path == "alternate") {
            parts = {{"alternate-mocam", &r}, {"alternate-bare", r.alternate_bare.get()}};
          }
          if (!r.ok) std::cerr << " FAILED\n";
          for (const auto& [key, part] : parts) {
            Acc& a = acc[t + "/" + q + "/" + key];
            if (!r.ok || part == nullptr) {
              ++a.failed;
              continue;
            }
            const double p50 = Summarize(part->oneway_us).p50;
            std::cerr << " " << key << " " << Fixed(r.seconds, 1) << " s, one-way p50 "
                      << Fixed(p50, 1) << " us";
            a.oneway.insert(a.oneway.end(), part->oneway_us.begin(), part->oneway_us.end());
            a.rtt.insert(a.rtt.end(), part->rtt_us.begin(), part->rtt_us.end());
            a.code.insert(a.code.end(), part->code_us.begin(), part->code_us.end());
            a.round_p50[round] = p50;
            a.lo_packets += part->lo_packets;
            a.exchanges += static_cast<std::uint64_t>(per_round + o.warmup);
            a.rejected += part->rejected;
            a.cpu_us_per_exchange_sum += part->cpu_us_per_exchange;
            ++a.runs;
          }
          if (r.ok) std::cerr << "\n";
        }
      }
    }
  }
  const std::uint64_t eth0_delta = ReadCounter("eth0", "tx_packets") - eth0;
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  json out;
  out["eth0_tx_packets"] = eth0_delta;
  out["seconds"] = wall;
  out["samples"] = o.samples;
  out["rounds"] = o.rounds;
  out["rows"] = json::array();
  std::printf(
      "\nLatency, us. one-way: A starts publishing a state -> B has computed the velocity from "
      "it (bare: has taken it); rtt: -> A has B's answer\n");
  std::printf("%-4s %-9s %-8s %-15s %8s %8s %8s %8s %7s  %s\n", "tx", "qos", "metric", "path",
              "p50", "p99", "p99.9", "max", "n", "x bare: p50 p99 p99.9");
  bool all_met = true;
  const auto per = [](std::uint64_t v, std::uint64_t by) {
    return by ? static_cast<double>(v) / static_cast<double>(by) : 0.0;
  };
  for (const std::string& t : o.transports) {
    for (const std::string& q : o.qos) {
      const Acc& bare = acc[t + "/" + q + "/bare"];
      // Each group against its own baseline: the separate runs against bare, the alternate
      // path's mocam against the bare ping-pong of the same processes.
      struct Group {
        std::string baseline;
        std::vector<std::string> paths;
        std::string judged;  // the path whose one-way figures are held to the targets
      };
      std::vector<Group> groups{{"bare", paths, "mocam"}};
      if (o.alternate) {
        groups.push_back(
            {"alternate-bare", {"alternate-bare", "alternate-mocam"}, "alternate-mocam"});
      }
      for (const Group& g : groups) {
        const Acc& base = acc[t + "/" + q + "/" + g.baseline];
        for (const std::string metric : {"one-way", "rtt"}) {
          const Percentiles pb = Summarize(metric == "rtt" ? base.rtt : base.oneway);
          json row{{"transport", t}, {"qos", q}, {"metric", metric}, {"baseline", g.baseline}};
          for (const std::string& path : g.paths) {
            const Acc& a = acc[t + "/" + q + "/" + path];
            const Percentiles pp = Summarize(metric == "rtt" ? a.rtt : a.oneway);
            std::printf("%-4s %-9s %-8s %-15s %8.1f %8.1f %8.1f %8.0f %7zu", t.c_str(), q.c_str(),
                        metric.c_str(), path.c_str(), pp.p50, pp.p99, pp.p999, pp.max, pp.n);
            json pj = ToJson(pp);
            pj["lo_packets_per_run"] = per(a.lo_packets, static_cast<std::uint64_t>(a.runs));
            pj["lo_packets_per_exchange"] = per(a.lo_packets, a.exchanges);
            pj["rejected"] = a.rejected;
            pj["cpu_us_per_exchange"] = a.runs ? a.cpu_us_per_exchange_sum / a.runs : 0.0;
            pj["failed_runs"] = a.failed;
            if (path != g.baseline) {
              const double r50 = pb.p50 > 0 ? pp.p50 / pb.p50 : 0;
              const double r99 = pb.p99 > 0 ? pp.p99 / pb.p99 : 0;
              const double r999 = pb.p999 > 0 ? pp.p999 / pb.p999 : 0;
              pj["ratio_p50"] = r50;
              pj["ratio_p99"] = r99;
              pj["ratio_p999"] = r999;
              std::printf("  %.2f %.2f %.2f", r50, r99, r999);
              if (path == g.judged && metric == "one-way") {
                const bool met = r50 <= 1.10 && r99 <= 1.5 && pp.n >= 10000 && pb.n >= 10000;
                all_met = all_met && met;
                row["targets_met"] = met;
                std::printf("  %s", met ? "targets met" : "targets NOT met");
              }
            }
            std::printf("\n");
            row[path] = pj;
          }
          out["rows"].push_back(row);
        }
        // Paired by round: the runs of one round follow each other within seconds (the
        // alternate path's two ping-pongs even run in the same processes), so the ratio of
        // their p50s is less exposed to the machine's drift than the pooled figures above.
        for (const std::string& path : g.paths) {
          if (path == g.baseline || path == "handoff") continue;
          std::vector<double> ratios;
          for (const auto& [round, p50] : acc[t + "/" + q + "/" + path].round_p50) {
            const auto b = base.round_p50.find(round);
            if (b != base.round_p50.end() && b->second > 0) ratios.push_back(p50 / b->second);
          }
          if (ratios.empty()) continue;
          std::sort(ratios.begin(), ratios.end());
          const std::size_t m = ratios.size() / 2;
          const double median = ratios.size() % 2 ? ratios[m] : 0.5 * (ratios[m - 1] + ratios[m]);
          const auto met =
              std::count_if(ratios.begin(), ratios.end(), [](double r) { return r <= 1.10; });
          const Percentiles code = Summarize(acc[t + "/" + q + "/" + path].code);
          std::printf(
              "%-4s %-9s %s one-way p50 / %s p50, by round: median %.2f, %.2f .. %.2f,"
              " <= 1.10 in %lld of %zu rounds; at B, sample taken -> velocity: p50 %.2f us"
              " p99 %.2f us\n",
              t.c_str(), q.c_str(), path.c_str(), g.baseline.c_str(), median, ratios.front(),
              ratios.back(), static_cast<long long>(met), ratios.size(), code.p50, code.p99);
          json pr{{"transport", t},           {"qos", q},         {"path", path},
                  {"baseline", g.baseline},   {"ratios", ratios}, {"median", median},
                  {"code_at_b", ToJson(code)}};
          out["paired"].push_back(pr);
        }
      }
      const Acc& moc = acc[t + "/" + q + "/mocam"];
      const Acc& hand = acc[t + "/" + q + "/handoff"];
      const auto cpu = [](const Acc& a) {
        return a.runs ? a.cpu_us_per_exchange_sum / a.runs : 0.0;
      };
      std::printf(
          "%-4s %-9s CPU per exchange (both processes, all threads): bare %.1f us, handoff "
          "%.1f us, mocam %.1f us\n",
          t.c_str(), q.c_str(), cpu(bare), cpu(hand), cpu(moc));
      std::printf(
          "%-4s %-9s lo packets per run: bare %.0f, mocam %.0f (%.2f / %.2f per exchange);"
          " rejected %llu; failed runs %d\n",
          t.c_str(), q.c_str(), per(bare.lo_packets, core::Idx(bare.runs)),
          per(moc.lo_packets, core::Idx(moc.runs)), per(bare.lo_packets, bare.exchanges),
          per(moc.lo_packets, moc.exchanges), static_cast<unsigned long long>(moc.rejected),
          bare.failed + moc.failed);
    }
  }
  std::printf("eth0 tx packets during the benchmark: %llu (%.0f s)\n",
              static_cast<unsigned long long>(eth0_delta), wall);
  out["targets_met"] = all_met;
  if (!o.json_out.empty()) std::ofstream(o.json_out) << out.dump(2);
  RemoveWorkdir(d);
  return 0;
}

// --- the bare lock-step exchange -------------------------------------------------------------
//
// What bare Fast DDS achieves with the same samples as a lock-step run of a scenario: one process
// per robot, each subscribed to the state and stage topics of exactly the robots its agent reads
// (runtime::LockstepPeers), plus two watchers (the coordinator and the recorder) subscribed to
// every robot's state topic; same payload, QoS (lock-step) and transports (shared memory and
// loopback UDP) as the run. Robot k writes global stage g = 4n + s (the committed state of step
// n on its state topic for s = 0, stage point X^{n,s} on its stage topic otherwise), waits until
// it has stage g of every peer, and writes g + 1: the lock-step protocol without any of mocam's
// code (no admission, no RK4, no recorder window). Its steps per second are the measured
// counterpart of the bounds of `dds_bench throughput`, CPU included.

struct ExchangeChildOptions {
  int index = 0;  // robot index in core::RobotIds order; >= robots: a watcher
  int domain = 213;
  int steps = 0;
  std::string scenario;
  std::string out;                  // result JSON; `out`.ready once matched
  std::string go;                   // starts once this file exists
  bool main_thread_writes = false;  // the main thread writes (woken per stage), not the listener
  bool data_sharing = false;        // state and stage endpoints allow data-sharing (AUTO)
};

int RunExchangeChild(const ExchangeChildOptions& o) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  const core::Scenario scenario = core::LoadScenarioFile(o.scenario);
  const std::vector<std::string> ids = core::RobotIds(scenario);
  const int robots = static_cast<int>(ids.size());
  const bool watcher = o.index >= robots;
  const core::LyapunovFunction L(scenario);
  std::vector<int> peers;
  int read_by = 0;  // robots that read this one: its stage topic's readers (state topic: + 2)
  if (watcher) {
    for (int r = 0; r < robots; ++r) peers.push_back(r);
  } else {
    peers = runtime::LockstepPeers(L, o.index);
    for (int r = 0; r < robots; ++r) {
      if (r == o.index) continue;
      const std::vector<int> of_r = runtime::LockstepPeers(L, r);
      if (std::find(of_r.begin(), of_r.end(), o.index) != of_r.end()) ++read_by;
    }
  }
  const fdds::DomainParticipantQos pqos =
      BareParticipantQos(true, "mocam-bench/exchange/" + std::to_string(o.index));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  int create_status = 0;
  fdds::DomainParticipant* p = CreateBareParticipant(pqos, o.domain, &create_status);
  if (p == nullptr) return create_status;
  // Not the generated type: its getKey is not thread-safe, and here, unlike in the ping-pong,
  // the main thread writes while Fast DDS's threads receive (dds::KeySafeType).
  fdds::TypeSupport type = dds::MakeTypeSupport<msg::RobotState>();
  type.register_type(p);
  const dds::TopicQos qos = StateQos("lockstep", o.data_sharing);
  std::map<std::string, fdds::Topic*> topics;
  const auto topic = [&](const std::string& name) {
    fdds::Topic*& t = topics[name];
    if (t == nullptr) t = p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    return t;
  };
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);

  // Received samples by global stage (robots), or in all (watchers). A robot writes stage g as
  // soon as it has stage g - 1 of every peer, on the thread that completed it (a Fast DDS
  // thread, as mocam's agents do: no hand-off), under `mutex`.
  const int stages = 4 * o.steps;
  const int need = static_cast<int>(peers.size());
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<int> have(core::Idx(stages), 0);
  int received = 0;
  int next = 0;  // the next stage to write
  bool write_failed = false;
  fdds::DataWriter* state_writer = nullptr;
  fdds::DataWriter* stage_writer = nullptr;
  msg::RobotState m = BarePayload(scenario);
  if (!watcher) m.robot_id(ids[core::Idx(o.index)]);
  const auto advance = [&] {  // under mutex
    while (!write_failed && next < stages && (next == 0 || have[core::Idx(next - 1)] >= need)) {
      m.step(static_cast<std::uint64_t>(next / 4));
      m.stage(static_cast<std::uint8_t>(next % 4));
      m.sequence_number(static_cast<std::uint64_t>(next + 1));
      m.t(kStepS * (next / 4));
      const ReturnCode_t rc =
          (next % 4 == 0 ? state_writer : stage_writer)->write(&m, fdds::HANDLE_NIL);
      if (rc != ReturnCode_t::RETCODE_OK) {
        std::cerr << "exchange " << o.index << ": write of stage " << next << " failed (code "
                  << rc() << ")\n";
        write_failed = true;
      }
      ++next;
    }
  };
  bool started = false;
  const auto done = [&] {  // under mutex
    if (watcher) return received >= robots * o.steps;
    return write_failed || (next == stages && have[core::Idx(stages - 1)] >= need);
  };
  // main_thread_writes: the main thread writes each stage once it may (under mutex).
  const auto main_may_write = [&] {
    return o.main_thread_writes && !watcher && !write_failed && next < stages &&
           (next == 0 || have[core::Idx(next - 1)] >= need);
  };
  std::deque<BareReaderListener> listeners;
  std::vector<fdds::DataReader*> readers;
  for (int r : peers) {
    for (const bool stage_topic : {false, true}) {
      if (stage_topic && watcher) continue;
      BareReaderListener& l = listeners.emplace_back();
      l.on_sample = [&](msg::RobotState& sample) {
        const std::uint64_t g = 4 * sample.step() + sample.stage();
        bool finished = false;
        {
          std::lock_guard<std::mutex> lock(mutex);
          ++received;
          if (g < have.size()) ++have[g];
          if (started && !watcher && !o.main_thread_writes) advance();
          finished = done() || (started && main_may_write());
        }
        if (finished) cv.notify_one();  // wakes the main thread when it has something to do
      };
      const std::string name = stage_topic ? dds::RobotStageTopic(ids[core::Idx(r)])
                                           : dds::RobotStateTopic(ids[core::Idx(r)]);
      readers.push_back(
          sub->create_datareader(topic(name), qos.reader, &l, fdds::StatusMask::all()));
      if (readers.back() == nullptr) return 3;
    }
  }
  BareWriterListener state_wl, stage_wl;
  if (!watcher) {
    state_writer = pub->create_datawriter(topic(dds::RobotStateTopic(ids[core::Idx(o.index)])),
                                          qos.writer, &state_wl, fdds::StatusMask::all());
    stage_writer = pub->create_datawriter(topic(dds::RobotStageTopic(ids[core::Idx(o.index)])),
                                          qos.writer, &stage_wl, fdds::StatusMask::all());
    if (state_writer == nullptr || stage_writer == nullptr) return 3;
  }

  json result;
  int status = 0;
  const bool matched = WaitUntil(
      [&] {
        if (!watcher &&
            (state_wl.matched.load() < read_by + 2 || stage_wl.matched.load() < read_by)) {
          return false;
        }
        for (const auto& l : listeners) {
          if (l.matched.load() < 1) return false;
        }
        return true;
      },
      std::chrono::seconds(60));
  if (!matched) {
    std::cerr << "exchange " << o.index << ": not matched within 60 s\n";
    status = 3;
  } else {
    std::ofstream(o.out + ".ready") << "ready\n";
    if (!WaitUntil([&] { return access(o.go.c_str(), F_OK) == 0; }, std::chrono::seconds(120))) {
      std::cerr << "exchange " << o.index << ": no start within 120 s\n";
      status = 3;
    }
  }
  if (status == 0) {
    const double cpu0 = ProcessCpuSeconds();
    const std::int64_t t_start = NowNs();
    std::unique_lock<std::mutex> lock(mutex);
    started = true;
    if (!watcher) advance();
    // Fails after kAnswerTimeout without progress.
    for (int progress = -1; !done() && status == 0;) {
      if (main_may_write()) {
        advance();
        continue;
      }
      const int now = watcher ? received : next;
      if (now == progress) {
        if (watcher) {
          std::cerr << "exchange watcher: " << received << " of " << robots * o.steps
                    << " states\n";
        } else {
          std::cerr << "exchange " << o.index << ": stage " << next - 1 << " of " << stages << ": "
                    << have[core::Idx(next - 1)] << " of " << need << " peers\n";
        }
        for (fdds::DataReader* reader : readers) {
          fdds::SampleRejectedStatus rejected;
          reader->get_sample_rejected_status(rejected);
          if (rejected.total_count > 0) {
            std::cerr << "  " << reader->get_topicdescription()->get_name() << ": "
                      << rejected.total_count << " sample(s) rejected (last reason "
                      << static_cast<int>(rejected.last_reason) << ")\n";
          }
        }
        status = 3;
        break;
      }
      progress = now;
      cv.wait_for(lock, kAnswerTimeout, [&] { return done() || main_may_write(); });
    }
    if (write_failed) status = 3;
    lock.unlock();
    result["t_start_ns"] = t_start;
    result["t_end_ns"] = NowNs();
    result["cpu_s"] = ProcessCpuSeconds() - cpu0;
    result["received"] = received;
  }
  for (fdds::DataWriter* w : {state_writer, stage_writer}) {
    if (w != nullptr) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  }
  const std::vector<std::string> bad = NonLoopbackSockets();
  for (const auto& s : bad) std::cerr << "NOT ON LOOPBACK: " << s << "\n";
  if (!bad.empty() && status == 0) status = 4;
  result["bad_sockets"] = bad;
  p->delete_contained_entities();
  factory->delete_participant(p);
  std::ofstream(o.out) << result.dump();
  return status;
}

struct ExchangeResult {
  bool ok = false;
  int processes = 0;
  double steps_per_s = 0;
  double seconds = 0;
  double cpu_s = 0;  // all processes, start to end
};

// Runs the bare exchange of `scenario_file`'s robots for `steps` steps on `domain`.
ExchangeResult RunExchange(Driver& d, const std::string& scenario_file, int steps, int domain,
                           bool main_thread_writes = false, bool data_sharing = false) {
  const core::Scenario scenario = core::LoadScenarioFile(scenario_file);
  const int robots = scenario.num_shadowees() + scenario.num_shadowers();
  ExchangeResult r;
  r.processes = robots + 2;
  const std::string go = d.workdir + "/exchange.go";
  const auto out = [&](int i) { return d.workdir + "/exchange." + std::to_string(i) + ".json"; };
  std::remove(go.c_str());
  std::vector<pid_t> pids;
  for (int i = 0; i < r.processes; ++i) {
    std::remove(out(i).c_str());
    std::remove((out(i) + ".ready").c_str());
    std::vector<std::string> args = {d.self,       "exchange-child",
                                     "--index",    std::to_string(i),
                                     "--domain",   std::to_string(domain),
                                     "--steps",    std::to_string(steps),
                                     "--scenario", scenario_file,
                                     "--out",      out(i),
                                     "--go",       go};
    if (main_thread_writes) args.push_back("--main-thread-writes");
    if (data_sharing) args.push_back("--data-sharing");
    pids.push_back(d.Spawn(args));
  }
  const bool ready = WaitUntil(
      [&] {
        for (int i = 0; i < r.processes; ++i) {
          if (access((out(i) + ".ready").c_str(), F_OK) != 0) return false;
        }
        return true;
      },
      std::chrono::seconds(60));
  if (ready) std::ofstream(go) << "go\n";
  // Without a start the children give up by themselves (120 s).
  const std::vector<int> st =
      d.WaitAll(pids, Clock::now() + std::chrono::seconds(ready ? 60 : 150) +
                          steps * std::chrono::milliseconds(20));
  std::int64_t t_start = 0, t_end = 0;
  bool ok = ready;
  for (int i = 0; i < r.processes; ++i) {
    if (st[core::Idx(i)] != 0) {
      std::cerr << "dds_bench: exchange process " << i << " exit " << st[core::Idx(i)] << "\n";
      ok = false;
    }
    try {
      json j;
      std::ifstream(out(i)) >> j;
      if (j.contains("t_start_ns")) {
        const auto s = j["t_start_ns"].get<std::int64_t>(), e = j["t_end_ns"].get<std::int64_t>();
        if (i < robots) {
          t_start = t_start == 0 ? s : std::min(t_start, s);
          t_end = std::max(t_end, e);
        }
        r.cpu_s += j["cpu_s"].get<double>();
      }
    } catch (const std::exception& e) {
      std::cerr << "dds_bench: exchange process " << i << ": bad output: " << e.what() << "\n";
      ok = false;
    }
    std::remove(out(i).c_str());
    std::remove((out(i) + ".ready").c_str());
  }
  std::remove(go.c_str());
  d.CleanShmIfKilled();
  r.seconds = static_cast<double>(t_end - t_start) * 1e-9;
  r.ok = ok && r.seconds > 0;
  r.steps_per_s = r.ok ? steps / r.seconds : 0.0;
  return r;
}

// `dds_bench exchange`: the bare exchange alone; with `sharing_rounds` > 0, that many rounds
// of the exchange without and with data-sharing, taking turns (the order alternates by round),
// and the ratio of their steps per second.
int RunBareExchange(const std::string& scenario_file, int steps, int domain,
                    bool main_thread_writes, bool data_sharing, int sharing_rounds) {
  Driver d = MakeDriver(scenario_file);
  const std::uint64_t eth0 = ReadCounter("eth0", "tx_packets");
  const auto report = [&](const ExchangeResult& r, bool sharing) {
    std::printf(
        "bare exchange of %s (%d processes, data-sharing %s), %d steps in %.2f s: %.1f steps/s "
        "(%.0f us per stage), %.2f cores\n",
        scenario_file.c_str(), r.processes, sharing ? "auto" : "off", steps, r.seconds,
        r.steps_per_s, 1e6 / (4 * r.steps_per_s), r.cpu_s / r.seconds);
    std::fflush(stdout);
  };
  int status = 0;
  if (sharing_rounds <= 0) {
    const ExchangeResult r =
        RunExchange(d, scenario_file, steps, domain, main_thread_writes, data_sharing);
    if (r.ok) {
      report(r, data_sharing);
    } else {
      std::printf("bare exchange: FAILED\n");
      status = 1;
    }
  } else {
    std::vector<double> ratios;
    double sum[2] = {0, 0};
    int n[2] = {0, 0};
    for (int round = 0; round < sharing_rounds; ++round) {
      double sps[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        const bool sharing = (k + round) % 2 == 1;
        const ExchangeResult r =
            RunExchange(d, scenario_file, steps, domain, main_thread_writes, sharing);
        if (!r.ok) {
          std::printf("bare exchange (data-sharing %s): FAILED\n", sharing ? "auto" : "off");
          status = 1;
          continue;
        }
        report(r, sharing);
        sps[sharing] = r.steps_per_s;
        sum[sharing] += r.steps_per_s;
        ++n[sharing];
      }
      if (sps[0] > 0 && sps[1] > 0) ratios.push_back(sps[1] / sps[0]);
    }
    std::sort(ratios.begin(), ratios.end());
    std::printf(
        "bare exchange, data-sharing auto / off: mean steps/s %.1f / %.1f; per-round ratios",
        n[1] ? sum[1] / n[1] : 0.0, n[0] ? sum[0] / n[0] : 0.0);
    for (double r : ratios) std::printf(" %.2f", r);
    std::printf("\n");
  }
  std::printf("eth0 tx packets: %llu\n",
              static_cast<unsigned long long>(ReadCounter("eth0", "tx_packets") - eth0));
  RemoveWorkdir(d);
  return status;
}

// --- dds_bench delivery: CPU per delivered sample, shared-memory transport vs data-sharing ----
//
// One bare writer process publishes `samples` state samples at `rate` Hz to `readers` bare
// reader processes of this host (the fan-out of a robot's state in a real-time run is 3: its
// partner, the coordinator, the recorder); each sample is a wake-up of every reader, as in a
// run. CPU per delivery = CPU time of the writer and of every reader (all threads, from matched
// to the end) / samples taken by the readers. The same transports (shared memory + UDP on
// 127.0.0.1) in both modes; `datasharing` only lets the state endpoints use data-sharing (AUTO),
// so the data goes through the writer's shared history instead of the SHM transport, while
// heartbeats, acknacks and discovery stay on the transports. The writer counts the
// `fast_datasharing_*` segments in /dev/shm once matched, less those there before the run:
// none without data-sharing, the writer's pool and one notification per reader with
// it.

struct DeliveryChildOptions {
  std::string role;     // writer | reader
  std::string sharing;  // shm | datasharing
  std::string qos;      // lockstep | realtime-watch | realtime-control
  int domain = 211;
  int samples = 0;
  int readers = 1;
  double rate = 1000;
  std::string out;
};

// The /dev/shm entries of Fast DDS's data-sharing (writer pools, reader notifications).
int DataSharingSegments() {
  int n = 0;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d)) {
      if (std::strncmp(e->d_name, "fast_datasharing_", 17) == 0) ++n;
    }
    closedir(d);
  }
  return n;
}

int RunDeliveryChild(const DeliveryChildOptions& o) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  const bool writer_role = o.role == "writer";
  const fdds::DomainParticipantQos pqos =
      BareParticipantQos(true, "mocam-bench/delivery/" + o.role);
  const bool control = o.qos == "realtime-control";
  const dds::TopicQos qos =
      StateQos(o.qos == "lockstep" ? "lockstep" : "realtime", o.sharing == "datasharing",
               control ? dds::StateReaderUse::kControl : dds::StateReaderUse::kWatch);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  int create_status = 0;
  fdds::DomainParticipant* p = CreateBareParticipant(pqos, o.domain, &create_status);
  if (p == nullptr) return create_status;
  fdds::TypeSupport type = dds::MakeTypeSupport<msg::RobotState>();
  type.register_type(p);
  fdds::Topic* topic =
      p->create_topic(dds::RobotStateTopic("bench"), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  json result;
  int status = 0;
  double cpu0 = 0;
  // The listeners outlive the entities (deleted below): Fast DDS calls them until then.
  BareWriterListener wl;
  BareReaderListener rl;
  std::atomic<int> taken{0};
  std::atomic<std::uint64_t> last{0};
  if (writer_role) {
    fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriter* writer =
        pub->create_datawriter(topic, qos.writer, &wl, fdds::StatusMask::all());
    if (writer == nullptr) return 3;
    if (!WaitUntil([&] { return wl.matched.load() >= o.readers; }, std::chrono::seconds(60))) {
      std::cerr << "delivery writer: " << wl.matched.load() << " of " << o.readers
                << " readers matched within 60 s\n";
      status = 3;
    } else {
      // The readers match the writer a moment after it matches them.
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      result["datasharing_segments"] = DataSharingSegments();
      cpu0 = ProcessCpuSeconds();
      msg::RobotState m;
      m.robot_id("bench");
      m.reason("");
      const auto period =
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate));
      auto next = Clock::now();
      for (int i = 1; i <= o.samples; ++i) {
        m.sequence_number(static_cast<std::uint64_t>(i));
        m.t(1e-3 * i);
        m.stamp_unix_ns(NowNs());
        writer->write(&m);
        next += period;
        std::this_thread::sleep_until(next);
      }
      writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
      result["cpu_s"] = ProcessCpuSeconds() - cpu0;
    }
  } else {
    fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    rl.on_sample = [&](msg::RobotState& m) {
      ++taken;
      last.store(m.sequence_number());
    };
    fdds::DataReader* reader =
        sub->create_datareader(topic, qos.reader, &rl, fdds::StatusMask::all());
    if (reader == nullptr) return 3;
    if (!WaitUntil([&] { return rl.matched.load() > 0; }, std::chrono::seconds(60))) {
      std::cerr << "delivery reader: not matched within 60 s\n";
      status = 3;
    } else {
      cpu0 = ProcessCpuSeconds();
      // Until the last sample, or a quiet second after the writer's run time (a best-effort
      // reader may miss the last one).
      const auto limit = Clock::now() + std::chrono::seconds(60) +
                         std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(o.samples / o.rate));
      while (last.load() < static_cast<std::uint64_t>(o.samples) && Clock::now() < limit) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      result["cpu_s"] = ProcessCpuSeconds() - cpu0;
      result["taken"] = taken.load();
    }
  }
  result["bad_sockets"] = NonLoopbackSockets();
  p->delete_contained_entities();
  factory->delete_participant(p);
  std::ofstream(o.out) << result.dump();
  return status;
}

struct DeliveryOptions {
  int samples = 5000;
  int readers = 3;
  double rate = 1000;
  int rounds = 3;
  int domain = 211;
  std::vector<std::string> qos{"realtime-watch", "realtime-control", "lockstep"};
  std::string json_out;
};

int RunDelivery(const DeliveryOptions& o) {
  Driver d = MakeDriver(std::string(MOCAM_SOURCE_DIR) + "/deploy/scenarios/paper-scenario-1.yaml");
  const std::uint64_t eth0 = ReadCounter("eth0", "tx_packets");
  struct Acc {
    double cpu_s = 0;
    std::uint64_t taken = 0;
    std::map<int, double> round_us;  // CPU per delivery of each round
    int failed = 0;
    int segments_min = 1 << 30, segments_max = -1;
  };
  std::map<std::string, Acc> acc;  // qos/mode
  const std::vector<std::string> modes{"shm", "datasharing"};
  json out;
  out["runs"] = json::array();
  for (int round = 0; round < o.rounds; ++round) {
    for (const std::string& q : o.qos) {
      for (std::size_t k = 0; k < modes.size(); ++k) {
        const std::string& mode = modes[(k + core::Idx(round)) % modes.size()];
        const auto args = [&](const std::string& role, const std::string& file) {
          return std::vector<std::string>{d.self,      "delivery-child",
                                          "--role",    role,
                                          "--sharing", mode,
                                          "--qos",     q,
                                          "--domain",  std::to_string(o.domain),
                                          "--samples", std::to_string(o.samples),
                                          "--readers", std::to_string(o.readers),
                                          "--rate",    std::to_string(o.rate),
                                          "--out",     file};
        };
        // The writer's count is taken relative to this: a crashed process leaves its segments.
        const int segments_before = DataSharingSegments();
        std::vector<pid_t> pids;
        std::vector<std::string> files;
        for (int r = 0; r <= o.readers; ++r) {
          files.push_back(d.workdir + "/delivery." + std::to_string(r) + ".json");
          std::remove(files.back().c_str());
          pids.push_back(d.Spawn(args(r == 0 ? "writer" : "reader", files.back())));
        }
        const std::vector<int> st =
            d.WaitAll(pids, Clock::now() + std::chrono::seconds(150) +
                                std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(o.samples / o.rate)));
        d.CleanShmIfKilled();
        Acc& a = acc[q + "/" + mode];
        double cpu = 0;
        std::uint64_t taken = 0;
        int segments = -1;
        bool ok = true;
        for (std::size_t r = 0; r < files.size(); ++r) {
          try {
            json j;
            std::ifstream(files[r]) >> j;
            if (st[r] != 0)
              std::cerr << "dds_bench: delivery process " << r << " exit " << st[r] << "\n";
            if (st[r] != 0 || !j.contains("cpu_s") || !j["bad_sockets"].empty()) ok = false;
            if (j.contains("cpu_s")) cpu += j["cpu_s"].get<double>();
            if (j.contains("taken")) taken += j["taken"].get<std::uint64_t>();
            if (j.contains("datasharing_segments")) {
              segments = j["datasharing_segments"].get<int>() - segments_before;
            }
          } catch (const std::exception& e) {
            std::cerr << "dds_bench: delivery process " << r << " (exit " << st[r]
                      << "): bad output: " << e.what() << "\n";
            ok = false;
          }
          std::remove(files[r].c_str());
        }
        const double us = taken ? 1e6 * cpu / static_cast<double>(taken) : 0.0;
        std::printf(
            "delivery: round %d %-16s %-11s %6llu deliveries, %.3f s CPU, %.1f us each; "
            "data-sharing segments %d%s\n",
            round + 1, q.c_str(), mode.c_str(), static_cast<unsigned long long>(taken), cpu, us,
            segments, ok ? "" : " FAILED");
        std::fflush(stdout);
        out["runs"].push_back({{"round", round + 1},
                               {"qos", q},
                               {"mode", mode},
                               {"cpu_s", cpu},
                               {"deliveries", taken},
                               {"us_per_delivery", us},
                               {"datasharing_segments", segments},
                               {"ok", ok}});
        if (!ok || taken == 0) {
          ++a.failed;
          continue;
        }
        a.cpu_s += cpu;
        a.taken += taken;
        a.round_us[round] = us;
        a.segments_min = std::min(a.segments_min, segments);
        a.segments_max = std::max(a.segments_max, segments);
      }
    }
  }
  std::printf(
      "\nCPU per delivery (writer + %d readers, all threads, / samples taken), %d samples at "
      "%g Hz per run, %d rounds, modes alternating:\n",
      o.readers, o.samples, o.rate, o.rounds);
  std::printf("%-16s %10s %12s %28s  %s\n", "qos", "shm us", "sharing us", "sharing/shm by round",
              "segments shm, sharing");
  out["summary"] = json::array();
  for (const std::string& q : o.qos) {
    const Acc& b = acc[q + "/shm"];
    const Acc& s = acc[q + "/datasharing"];
    const double ub = b.taken ? 1e6 * b.cpu_s / static_cast<double>(b.taken) : 0.0;
    const double us = s.taken ? 1e6 * s.cpu_s / static_cast<double>(s.taken) : 0.0;
    std::vector<double> ratios;
    for (const auto& [round, v] : s.round_us) {
      const auto it = b.round_us.find(round);
      if (it != b.round_us.end() && it->second > 0) ratios.push_back(v / it->second);
    }
    std::sort(ratios.begin(), ratios.end());
    std::string rs;
    for (double r : ratios) rs += Fixed(r, 2) + " ";
    std::printf("%-16s %10.1f %12.1f %28s  %d..%d, %d..%d%s\n", q.c_str(), ub, us, rs.c_str(),
                b.segments_min, b.segments_max, s.segments_min, s.segments_max,
                b.failed + s.failed ? " (failed runs)" : "");
    out["summary"].push_back({{"qos", q},
                              {"shm_us_per_delivery", ub},
                              {"datasharing_us_per_delivery", us},
                              {"ratio", ub > 0 ? us / ub : 0.0},
                              {"ratios_by_round", ratios},
                              {"failed_runs", b.failed + s.failed}});
  }
  const std::uint64_t eth0_delta = ReadCounter("eth0", "tx_packets") - eth0;
  std::printf("eth0 tx packets during the benchmark: %llu\n",
              static_cast<unsigned long long>(eth0_delta));
  out["eth0_tx_packets"] = eth0_delta;
  if (!o.json_out.empty()) std::ofstream(o.json_out) << out.dump(2);
  RemoveWorkdir(d);
  return 0;
}

// --- dds_bench throughput --------------------------------------------------------------------

struct ThroughputOptions {
  std::string mocam;  // the mocam binary
  std::string scenario;
  std::string out;
  int domain = 212;        // of the run
  int ping_domain = 213;   // of the ping-pongs
  int rtt_samples = 4000;  // per path, half before and half after the run
  int warmup = 300;
  double t_max = 0;  // > 0: override integration.t_max
  int timeout_s = 0;
  int exchange_steps = 2000;  // of the bare exchange after the run (0: none)
  std::string json_out;
};

// CPU seconds (user + system) of every process whose parent is `parent`, by PID, with its
// command line (argv joined by spaces).
void SampleChildren(pid_t parent, std::map<pid_t, std::pair<std::string, double>>* cpu) {
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  DIR* d = opendir("/proc");
  if (d == nullptr) return;
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/stat");
    std::string stat;
    std::getline(in, stat);
    const std::size_t close_paren = stat.rfind(')');
    if (close_paren == std::string::npos) continue;
    std::istringstream f(stat.substr(close_paren + 2));
    std::vector<std::string> v;
    std::string x;
    while (f >> x && v.size() < 15) v.push_back(x);
    // Fields after the name: state ppid pgrp session tty tpgid flags minflt cminflt majflt
    // cmajflt utime stime ...
    if (v.size() < 13 || std::atoi(v[1].c_str()) != parent) continue;
    const double seconds = (std::atof(v[11].c_str()) + std::atof(v[12].c_str())) / tick;
    std::ifstream cl(std::string("/proc/") + e->d_name + "/cmdline");
    std::string cmd((std::istreambuf_iterator<char>(cl)), std::istreambuf_iterator<char>());
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    (*cpu)[pid] = {cmd, seconds};
  }
  closedir(d);
}

int RunThroughput(const ThroughputOptions& o) {
  Driver d = MakeDriver(o.scenario);
  const std::uint64_t eth0 = ReadCounter("eth0", "tx_packets");
  std::vector<double> bare_rtt, mocam_rtt, bare_oneway;
  double bare_cpu = 0, mocam_cpu = 0;
  int bare_runs = 0, mocam_runs = 0;
  const auto pings = [&](const char* when) {
    for (const std::string path : {"bare", "mocam"}) {
      Driver::PairResult r =
          d.RunPair(path, "shm", "lockstep", o.ping_domain, o.rtt_samples / 2 + o.warmup, o.warmup);
      d.CleanShmIfKilled();
      std::cerr << "throughput: " << path << " ping-pong " << when << ": "
                << (r.ok ? "rtt p50 " + Fixed(Summarize(r.rtt_us).p50, 1) + " us" : "FAILED")
                << "\n";
      if (!r.ok) continue;
      auto& v = path == "bare" ? bare_rtt : mocam_rtt;
      v.insert(v.end(), r.rtt_us.begin(), r.rtt_us.end());
      if (path == "bare") {
        bare_oneway.insert(bare_oneway.end(), r.oneway_us.begin(), r.oneway_us.end());
      }
      (path == "bare" ? bare_cpu : mocam_cpu) += r.cpu_us_per_exchange;
      ++(path == "bare" ? bare_runs : mocam_runs);
    }
  };
  pings("before the run");

  // The scenario, with t_max overridden if asked.
  std::string scenario_file = o.scenario;
  if (o.t_max > 0) {
    std::ifstream in(o.scenario);
    std::stringstream text;
    text << in.rdbuf();
    std::string replaced = text.str();
    std::smatch m;
    if (!std::regex_search(replaced, m, std::regex("\\n\\s+t_max:\\s*([0-9.eE+-]+)"))) {
      throw std::runtime_error("no integration.t_max in " + o.scenario);
    }
    replaced.replace(static_cast<std::size_t>(m.position(1)), static_cast<std::size_t>(m.length(1)),
                     Fixed(o.t_max, 3));
    scenario_file = d.workdir + "/scenario.yaml";
    std::ofstream(scenario_file) << replaced;
  }
  const core::Scenario scenario = core::LoadScenarioFile(scenario_file);
  const int robots = scenario.num_shadowees() + scenario.num_shadowers();

  // mocam run, its output read line by line and time-stamped; the CPU time of its processes
  // sampled every 200 ms.
  std::vector<std::string> args = {o.mocam,    "run",      scenario_file,
                                   "--out",    o.out,      "--mode",
                                   "lockstep", "--domain", std::to_string(o.domain)};
  if (o.timeout_s > 0) {
    args.push_back("--timeout");
    args.push_back(std::to_string(o.timeout_s));
  }
  int out_fd = -1;
  const auto run_start = Clock::now();
  const pid_t pid = mocam::bench::SpawnWithOutputPipe(args, &out_fd);
  std::optional<Clock::time_point> started, done;
  std::string done_line;
  int stalls = 0, lost = 0;
  std::map<pid_t, std::pair<std::string, double>> cpu_at_start, cpu_at_done, cpu_last;
  std::ofstream log(o.out + ".log");
  {
    std::string buffer;
    char chunk[65536];
    auto next_sample = Clock::now();
    for (;;) {
      pollfd pfd{out_fd, POLLIN, 0};
      const int ready = poll(&pfd, 1, 200);
      if (Clock::now() >= next_sample) {
        SampleChildren(pid, &cpu_last);
        next_sample = Clock::now() + std::chrono::milliseconds(200);
      }
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) continue;
      const ssize_t n = read(out_fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      const auto now = Clock::now();
      buffer.append(chunk, static_cast<std::size_t>(n));
      std::size_t nl;
      while ((nl = buffer.find('\n')) != std::string::npos) {
        const std::string line = buffer.substr(0, nl);
        buffer.erase(0, nl + 1);
        log << Fixed(std::chrono::duration<double>(now - run_start).count(), 3) << " " << line
            << "\n";
        if (line.rfind("[coordinator]", 0) == 0) {
          if (!started && line.find("all ready; start") != std::string::npos) {
            started = now;
            SampleChildren(pid, &cpu_at_start);
          }
          if (!done && line.find("] done: ") != std::string::npos) {
            done = now;
            done_line = line;
            SampleChildren(pid, &cpu_at_done);
          }
        }
        if (line.find("republished") != std::string::npos) ++stalls;
        if (line.find("DDS lost") != std::string::npos) ++lost;
      }
    }
  }
  close(out_fd);
  int st = 0;
  rusage tree{};
  wait4(pid, &st, 0, &tree);
  const int run_status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  std::cerr << "throughput: mocam run exit " << run_status << "\n";

  pings("after the run");
  // The bare exchange of the same robots, peers, watchers and QoS (on the ping-pongs' domain).
  ExchangeResult exchange;
  if (o.exchange_steps > 0) {
    exchange = RunExchange(d, scenario_file, o.exchange_steps, o.ping_domain);
    std::cerr << "throughput: bare exchange: "
              << (exchange.ok ? Fixed(exchange.steps_per_s, 1) + " steps/s" : "FAILED") << "\n";
  }
  const std::uint64_t eth0_delta = ReadCounter("eth0", "tx_packets") - eth0;

  // Steps: the committed steps up to the coordinator's t_end ("done: ... at t = X s").
  double t_end = 0;
  {
    std::smatch m;
    if (std::regex_search(done_line, m, std::regex("at t = ([0-9.eE+-]+) s"))) {
      t_end = std::stod(m[1]);
    }
  }
  const double h = scenario.integration.step_s;
  const double steps = std::round(t_end / h);
  const double seconds =
      started && done ? std::chrono::duration<double>(*done - *started).count() : 0.0;
  const double steps_per_s = seconds > 0 ? steps / seconds : 0.0;
  const Percentiles pb = Summarize(bare_rtt), pm = Summarize(mocam_rtt);

  // The bounds. Latency (the issue's): a stage of a coupled team is one round trip (robot i's
  // stage point out, its peer's, computed from it, back), so a step takes >= 4 bare round trips.
  const double latency_bound = pb.p50 > 0 ? 1e6 / (4.0 * pb.p50) : 0.0;
  // The protocol's own: since every robot computes a stage at the same time (a shadower
  // evaluates its shadowee's input itself, runtime::LockstepAgent), a stage is one message from
  // each robot, so a step takes >= 4 bare one-way latencies.
  const Percentiles pw = Summarize(bare_oneway);
  const double one_way_bound = pw.p50 > 0 ? 1e6 / (4.0 * pw.p50) : 0.0;
  // CPU: every stage sample is delivered to every robot that needs it, and each committed state
  // (one sample in four: the state topic; stage points go on the stage topic) to the recorder
  // and the coordinator; on `cores` cores a stage takes >= deliveries x (bare CPU per delivery)
  // / cores.
  const core::LyapunovFunction L(scenario);
  double deliveries = 0;
  for (int j = 0; j < robots; ++j) {
    deliveries += static_cast<double>(runtime::LockstepPeers(L, j).size());
  }
  deliveries += 2.0 * robots / 4.0;
  const double cores = static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN));
  const double bare_cpu_per_delivery_us = bare_runs ? bare_cpu / bare_runs / 2.0 : 0.0;
  const double mocam_cpu_per_delivery_us = mocam_runs ? mocam_cpu / mocam_runs / 2.0 : 0.0;
  const double cpu_bound = bare_cpu_per_delivery_us > 0
                               ? 1e6 * cores / (4.0 * deliveries * bare_cpu_per_delivery_us)
                               : 0.0;
  const double bound = cpu_bound > 0 ? std::min(latency_bound, cpu_bound) : latency_bound;
  const double share_latency = latency_bound > 0 ? steps_per_s / latency_bound : 0.0;
  const double share = bound > 0 ? steps_per_s / bound : 0.0;

  // CPU of the run's processes between start and done, by role.
  std::map<std::string, double> role_cpu;
  std::map<std::string, int> role_count;
  for (const auto& [child, info] : cpu_at_done) {
    const auto before = cpu_at_start.find(child);
    const double used = info.second - (before == cpu_at_start.end() ? 0.0 : before->second.second);
    std::string role = "other";
    for (const char* r : {"agent", "recorder", "coordinator"}) {
      if (info.first.find(std::string(" ") + r + " ") != std::string::npos ||
          info.first.find(std::string(" ") + r) == info.first.size() - std::strlen(r) - 1) {
        role = r;
      }
    }
    role_cpu[role] += used;
    role_count[role] += 1;
  }
  double run_cpu = 0;
  for (const auto& [role, c] : role_cpu) run_cpu += c;
  const double tree_cpu = static_cast<double>(tree.ru_utime.tv_sec + tree.ru_stime.tv_sec) +
                          static_cast<double>(tree.ru_utime.tv_usec + tree.ru_stime.tv_usec) * 1e-6;

  std::printf("\nLock-step throughput: %s (%d robots, lock-step, %s)\n", scenario.name.c_str(),
              robots, o.t_max > 0 ? ("t_max " + Fixed(o.t_max, 0) + " s").c_str() : "full t_max");
  std::printf("  run: exit %d, %s\n", run_status, done_line.c_str());
  std::printf(
      "  %.0f steps in %.2f s (coordinator start -> done) = %.1f steps/s (%.0f us per stage)\n",
      steps, seconds, steps_per_s, steps_per_s > 0 ? 1e6 / (4 * steps_per_s) : 0.0);
  std::printf(
      "  round trip, lock-step QoS, SHM: bare p50 %.1f us p99 %.1f us (n = %zu); mocam p50 "
      "%.1f us p99 %.1f us (n = %zu)\n",
      pb.p50, pb.p99, pb.n, pm.p50, pm.p99, pm.n);
  std::printf(
      "  latency bound 1/(4 x bare rtt p50) = %.1f steps/s: measured %.1f%% (target >= 70%%)"
      " -> %s\n",
      latency_bound, 100 * share_latency, share_latency >= 0.7 ? "met" : "NOT met");
  std::printf("  one-way bound 1/(4 x bare one-way p50 %.1f us) = %.1f steps/s: measured %.1f%%\n",
              pw.p50, one_way_bound, one_way_bound > 0 ? 100 * steps_per_s / one_way_bound : 0.0);
  std::printf(
      "  CPU bound %g cores / (4 x %g deliveries per stage x %.1f us bare CPU per delivery)"
      " = %.1f steps/s\n",
      cores, deliveries, bare_cpu_per_delivery_us, cpu_bound);
  std::printf("  min of the two = %.1f steps/s: measured %.1f%% -> %s\n", bound, 100 * share,
              share >= 0.7 ? "met" : "NOT met");
  if (exchange.ok) {
    std::printf(
        "  bare exchange (%d processes: the robots with the same peers, 2 watchers; same "
        "payload, QoS, transports), %d steps: %.1f steps/s (%.0f us per stage), %.2f cores,"
        " %.1f us CPU per delivery: measured %.1f%% of it\n",
        exchange.processes, o.exchange_steps, exchange.steps_per_s,
        1e6 / (4 * exchange.steps_per_s), exchange.cpu_s / exchange.seconds,
        1e6 * exchange.cpu_s / (4.0 * o.exchange_steps * deliveries),
        100 * steps_per_s / exchange.steps_per_s);
  } else if (o.exchange_steps > 0) {
    std::printf("  bare exchange: FAILED\n");
  }
  std::printf("  CPU between start and done: %.2f s in %.2f s wall (%.2f cores):", run_cpu, seconds,
              seconds > 0 ? run_cpu / seconds : 0.0);
  for (const auto& [role, c] : role_cpu) {
    std::printf(" %s %.2f s (%d)", role.c_str(), c, role_count[role]);
  }
  std::printf(
      "\n  = %.0f us CPU per stage, %.1f us per delivery (mocam ping-pong: %.1f us per "
      "delivery); whole run tree %.2f s CPU\n",
      steps > 0 ? 1e6 * run_cpu / (4 * steps) : 0.0,
      steps > 0 ? 1e6 * run_cpu / (4 * steps * deliveries) : 0.0, mocam_cpu_per_delivery_us,
      tree_cpu);
  std::printf("  stall republications %d, DDS lost-sample reports %d; eth0 tx packets %llu\n",
              stalls, lost, static_cast<unsigned long long>(eth0_delta));

  json roles = json::object();
  for (const auto& [role, c] : role_cpu)
    roles[role] = {{"cpu_s", c}, {"processes", role_count[role]}};
  json out{{"scenario", scenario.name},
           {"robots", robots},
           {"t_max_override", o.t_max},
           {"run_exit", run_status},
           {"done_line", done_line},
           {"steps", steps},
           {"seconds", seconds},
           {"steps_per_s", steps_per_s},
           {"bare_rtt", ToJson(pb)},
           {"mocam_rtt", ToJson(pm)},
           {"latency_bound_steps_per_s", latency_bound},
           {"share_of_latency_bound", share_latency},
           {"bare_oneway", ToJson(pw)},
           {"one_way_bound_steps_per_s", one_way_bound},
           {"target_met", share_latency >= 0.7},
           {"deliveries_per_stage", deliveries},
           {"bare_cpu_us_per_delivery", bare_cpu_per_delivery_us},
           {"mocam_cpu_us_per_delivery", mocam_cpu_per_delivery_us},
           {"cpu_bound_steps_per_s", cpu_bound},
           {"bound_steps_per_s", bound},
           {"share_of_bound", share},
           {"run_cpu_s", run_cpu},
           {"run_cpu_by_role", roles},
           {"bare_exchange", exchange.ok ? json{{"steps", o.exchange_steps},
                                                {"processes", exchange.processes},
                                                {"steps_per_s", exchange.steps_per_s},
                                                {"seconds", exchange.seconds},
                                                {"cpu_s", exchange.cpu_s},
                                                {"share", steps_per_s / exchange.steps_per_s}}
                                         : json()},
           {"stall_republications", stalls},
           {"lost_reports", lost},
           {"eth0_tx_packets", eth0_delta}};
  if (!o.json_out.empty()) std::ofstream(o.json_out) << out.dump(2);
  if (scenario_file != o.scenario) std::remove(scenario_file.c_str());
  RemoveWorkdir(d);
  return seconds > 0 ? 0 : 1;
}

// --- dds_bench cpu: what mocam's code costs per sample, without DDS -------------------------

// The work robot B's agent thread does per sample in the mocam path, on one thread and without
// any DDS call: the copy into the Inbox event and its queue (no wake-up), FromMessage, Admit,
// ToRobotSample, the control step, ToMessage (StateWriter::Publish without the write).
int RunCpu(const std::string& scenario_file, int iterations) {
  const core::Scenario scenario = core::LoadScenarioFile(scenario_file);
  const dds::RunSettings run = RunFor("realtime");
  const int me = scenario.num_shadowees();
  const core::LyapunovFunction L(scenario);
  std::vector<core::Vec2> z;
  core::RobotPositions(scenario, core::InitialState(scenario), &z);
  runtime::SimulatedPlant plant(z[core::Idx(me)]);
  runtime::RealtimeAgent agent(L, me, &plant, 0.5, 1.0);
  dds::StateFilter filter(scenario, {run.run_id, run.stale_timeout, {}});
  services::Inbox inbox;
  msg::RobotState incoming = BarePayload(scenario);
  const std::string sender = dds::AgentParticipantName(scenario.shadowees[0].id);
  dds::SampleMeta meta;
  meta.sender = sender;
  std::vector<services::InboxEvent> events;
  double t_s = 0;
  std::optional<runtime::RobotSample> latest;
  std::int64_t ns[6] = {0, 0, 0, 0, 0, 0};
  std::uint64_t checksum = 0;
  for (int i = 1; i <= iterations; ++i) {
    incoming.sequence_number(static_cast<std::uint64_t>(i));
    const std::int64_t a = NowNs();
    meta.received = Clock::now();
    inbox.Push(services::StateArrival{incoming, meta, scenario.shadowees[0].id});
    inbox.WaitAndDrain(Clock::now(), &events);
    const std::int64_t b = NowNs();
    auto& arrival = std::get<services::StateArrival>(events.front());
    const dds::RobotStateSample wire = dds::FromMessage(arrival.data);
    const std::int64_t c = NowNs();
    const dds::Admission verdict =
        filter.Admit(wire, dds::ToOrigin(std::move(arrival.meta), arrival.topic_robot_id));
    const std::int64_t d = NowNs();
    latest = dds::ToRobotSample(arrival.data, core::RobotIndex(scenario, wire.robot_id));
    const std::int64_t e = NowNs();
    t_s += kStepS;
    const runtime::RealtimeAgent::Tick tick = agent.Step(
        [&](int) {
          return std::optional<runtime::PeerState>(runtime::PeerState{*latest, 1e-4});
        },
        t_s, kStepS);
    const std::int64_t f = NowNs();
    msg::RobotState outgoing = dds::ToMessage(scenario, tick.sample, false);
    outgoing.run_id(run.run_id);
    outgoing.sequence_number(static_cast<std::uint64_t>(i));
    outgoing.reason(tick.reason.c_str());
    const std::int64_t g = NowNs();
    events.clear();
    checksum += verdict.accepted() ? outgoing.sequence_number() : 0;
    ns[0] += b - a;
    ns[1] += c - b;
    ns[2] += d - c;
    ns[3] += e - d;
    ns[4] += f - e;
    ns[5] += g - f;
  }
  const char* names[6] = {"StateArrival copy + Inbox push/drain (no wake-up)",
                          "FromMessage",
                          "StateFilter::Admit",
                          "RobotIndex + ToRobotSample",
                          "RealtimeAgent::Step (ShareInput of (6), plant)",
                          "ToMessage (StateWriter::Publish)"};
  std::printf("\nmocam's own code per sample at robot B (%d samples, one thread, no DDS)\n",
              iterations);
  double total = 0;
  json out;
  for (int k = 0; k < 6; ++k) {
    const double per = static_cast<double>(ns[k]) / iterations;
    total += per;
    std::printf("  %-52s %8.0f ns\n", names[k], per);
    out[names[k]] = per;
  }
  std::printf("  %-52s %8.0f ns (admitted %llu of %d)\n", "total", total,
              static_cast<unsigned long long>(filter.accepted()), iterations);
  out["total_ns"] = total;
  if (checksum == 0) std::printf("(nothing admitted)\n");
  return 0;
}

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string x;
  while (std::getline(in, x, ',')) {
    if (!x.empty()) out.push_back(x);
  }
  return out;
}

}  // namespace
}  // namespace mocam::bench

int main(int argc, char** argv) {
  using namespace mocam::bench;
  CLI::App app{"dds_bench: mocam's DDS path against bare Fast DDS (docs/PERFORMANCE.md)"};
  app.require_subcommand(1);

  ChildOptions child;
  CLI::App* c = app.add_subcommand("child", "internal: one robot of a ping-pong");
  c->add_option("--role", child.role)->required()->check(CLI::IsMember({"ping", "echo"}));
  c->add_option("--path", child.path)
      ->required()
      ->check(CLI::IsMember({"bare", "handoff", "mocam", "inbox", "alternate"}));
  c->add_option("--transport", child.transport)->required()->check(CLI::IsMember({"shm", "udp"}));
  c->add_option("--qos", child.qos)->required()->check(CLI::IsMember({"lockstep", "realtime"}));
  c->add_option("--domain", child.domain)->check(CLI::Range(200, 230));
  c->add_option("--count", child.count)->required();
  c->add_option("--out", child.out)->required();
  c->add_option("--scenario", child.scenario)->required();
  c->add_option("--profiles-dir", child.profiles_dir);

  LatencyOptions lat;
  std::string transports = "shm,udp", qos = "lockstep,realtime";
  CLI::App* l = app.add_subcommand("latency", "mocam vs bare Fast DDS ping-pong latency");
  l->add_option("--samples", lat.samples, "samples per configuration and path (after warm-up)");
  l->add_option("--rounds", lat.rounds, "bare and mocam alternate this many times");
  l->add_option("--warmup", lat.warmup, "samples dropped at the start of every ping-pong");
  l->add_option("--domain", lat.domain)->check(CLI::Range(200, 230));
  l->add_option("--transports", transports, "shm,udp");
  l->add_option("--qos", qos, "lockstep,realtime");
  l->add_option("--scenario", lat.scenario, "two robots: its first shadowee and its shadower");
  l->add_option("--json", lat.json_out, "write the figures here");
  l->add_option("--alternate", lat.alternate,
                "also run bare and mocam in the same processes, taking turns sample by sample")
      ->default_val(true);

  ThroughputOptions thr;
  CLI::App* t = app.add_subcommand("throughput", "lock-step steps/s against the bare bound");
  t->add_option("--mocam", thr.mocam, "the mocam binary")->required();
  t->add_option("--scenario", thr.scenario)->required();
  t->add_option("--out", thr.out, "output directory of the run")->required();
  t->add_option("--domain", thr.domain)->check(CLI::Range(200, 230));
  t->add_option("--ping-domain", thr.ping_domain)->check(CLI::Range(200, 230));
  t->add_option("--rtt-samples", thr.rtt_samples, "round trips per path (half before, half after)");
  t->add_option("--t-max", thr.t_max, "override integration.t_max of the scenario, s");
  t->add_option("--timeout", thr.timeout_s, "mocam run --timeout, s");
  t->add_option("--exchange-steps", thr.exchange_steps,
                "steps of the bare lock-step exchange after the run (0: none)");
  t->add_option("--json", thr.json_out, "write the figures here");

  ExchangeChildOptions xchild;
  CLI::App* xc = app.add_subcommand("exchange-child", "internal: one process of a bare exchange");
  xc->add_option("--index", xchild.index)->required()->check(CLI::NonNegativeNumber);
  xc->add_option("--domain", xchild.domain)->check(CLI::Range(200, 230));
  xc->add_option("--steps", xchild.steps)->required()->check(CLI::PositiveNumber);
  xc->add_option("--scenario", xchild.scenario)->required();
  xc->add_option("--out", xchild.out)->required();
  xc->add_option("--go", xchild.go)->required();
  xc->add_flag("--main-thread-writes", xchild.main_thread_writes);
  xc->add_flag("--data-sharing", xchild.data_sharing);

  std::string x_scenario = lat.scenario;
  int x_steps = 2000, x_domain = 213;
  bool x_main_thread_writes = false, x_data_sharing = false;
  int x_sharing_rounds = 0;
  CLI::App* x = app.add_subcommand(
      "exchange", "bare Fast DDS lock-step exchange of a scenario's robots, steps/s");
  x->add_option("--scenario", x_scenario);
  x->add_option("--steps", x_steps)->check(CLI::PositiveNumber);
  x->add_option("--domain", x_domain)->check(CLI::Range(200, 230));
  x->add_flag("--main-thread-writes", x_main_thread_writes,
              "robots write from their main thread, woken per stage, instead of on the Fast DDS "
              "thread that completed the stage (a test of concurrent key computation)");
  x->add_flag("--data-sharing", x_data_sharing,
              "state and stage endpoints allow data-sharing (Fast DDS AUTO)");
  x->add_option("--alternate-data-sharing", x_sharing_rounds,
                "rounds of the exchange without and with data-sharing, taking turns; prints "
                "the ratio of steps/s")
      ->check(CLI::NonNegativeNumber);

  DeliveryChildOptions dchild;
  CLI::App* dc = app.add_subcommand("delivery-child", "internal: one process of `delivery`");
  dc->add_option("--role", dchild.role)->required()->check(CLI::IsMember({"writer", "reader"}));
  dc->add_option("--sharing", dchild.sharing)
      ->required()
      ->check(CLI::IsMember({"shm", "datasharing"}));
  dc->add_option("--qos", dchild.qos)
      ->required()
      ->check(CLI::IsMember({"lockstep", "realtime-watch", "realtime-control"}));
  dc->add_option("--domain", dchild.domain)->check(CLI::Range(200, 230));
  dc->add_option("--samples", dchild.samples)->required()->check(CLI::PositiveNumber);
  dc->add_option("--readers", dchild.readers)->check(CLI::Range(1, 64));
  dc->add_option("--rate", dchild.rate)->check(CLI::Range(1.0, 100000.0));
  dc->add_option("--out", dchild.out)->required();

  DeliveryOptions del;
  std::string del_qos = "realtime-watch,realtime-control,lockstep";
  CLI::App* dv = app.add_subcommand(
      "delivery", "CPU per delivered sample: shared-memory transport vs data-sharing");
  dv->add_option("--samples", del.samples, "samples per run")->check(CLI::PositiveNumber);
  dv->add_option("--readers", del.readers, "reader processes")->check(CLI::Range(1, 64));
  dv->add_option("--rate", del.rate, "samples per second")->check(CLI::Range(1.0, 100000.0));
  dv->add_option("--rounds", del.rounds, "rounds; the two modes alternate in each")
      ->check(CLI::PositiveNumber);
  dv->add_option("--domain", del.domain)->check(CLI::Range(200, 230));
  dv->add_option("--qos", del_qos, "realtime-watch,realtime-control,lockstep");
  dv->add_option("--json", del.json_out, "write the figures here");

  int cpu_iterations = 200000;
  std::string cpu_scenario = lat.scenario;
  CLI::App* u = app.add_subcommand("cpu", "mocam's per-sample code at robot B, without DDS");
  u->add_option("--iterations", cpu_iterations);
  u->add_option("--scenario", cpu_scenario);

  CLI11_PARSE(app, argc, argv);
  try {
    if (c->parsed()) return RunChild(child);
    if (l->parsed()) {
      lat.transports = SplitComma(transports);
      lat.qos = SplitComma(qos);
      return RunLatency(lat);
    }
    if (t->parsed()) return RunThroughput(thr);
    if (xc->parsed()) return RunExchangeChild(xchild);
    if (x->parsed()) {
      return RunBareExchange(x_scenario, x_steps, x_domain, x_main_thread_writes, x_data_sharing,
                             x_sharing_rounds);
    }
    if (dc->parsed()) return RunDeliveryChild(dchild);
    if (dv->parsed()) {
      del.qos = SplitComma(del_qos);
      for (const std::string& q : del.qos) {
        if (q != "lockstep" && q != "realtime-watch" && q != "realtime-control") {
          std::cerr << "dds_bench delivery: unknown --qos '" << q
                    << "' (lockstep, realtime-watch, realtime-control)\n";
          return 2;
        }
      }
      return RunDelivery(del);
    }
    if (u->parsed()) return RunCpu(cpu_scenario, cpu_iterations);
  } catch (const std::exception& e) {
    std::cerr << "dds_bench: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
