// A tiny mocam DDS process for the multi-process tests and the confinement measurement.
//
//   dds_test_child publish   --domain D --robot ID [--name N] [--count C] [--period-ms P]
//                            [--run-id R] [--wait-readers K]
//   dds_test_child subscribe --domain D --robot ID --count C [--timeout-ms T]
//
// publish: a confined participant (default name mocam/agent/ID) publishes C states of robot ID
// (0: until SIGTERM/SIGINT) every P ms, after K readers matched; exits 0 after a clean delete.
// subscribe: receives C states of robot ID and prints how many, from whom, and the sockets.

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/dds/participant.h"
#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct Args {
  std::string mode;
  int domain = -1;
  std::string robot;
  std::string name;
  long count = 0;
  long period_ms = 10;
  unsigned long long run_id = 0;
  long wait_readers = 0;
  long timeout_ms = 20000;
};

Args Parse(int argc, char** argv) {
  Args a;
  if (argc < 2) throw std::invalid_argument("usage: dds_test_child publish|subscribe ...");
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* v = argv[i + 1];
    if (key == "--domain")
      a.domain = std::atoi(v);
    else if (key == "--robot")
      a.robot = v;
    else if (key == "--name")
      a.name = v;
    else if (key == "--count")
      a.count = std::atol(v);
    else if (key == "--period-ms")
      a.period_ms = std::atol(v);
    else if (key == "--run-id")
      a.run_id = std::strtoull(v, nullptr, 10);
    else if (key == "--wait-readers")
      a.wait_readers = std::atol(v);
    else if (key == "--timeout-ms")
      a.timeout_ms = std::atol(v);
    else
      throw std::invalid_argument("unknown option " + key);
  }
  if (a.domain < 0 || a.robot.empty()) throw std::invalid_argument("--domain and --robot needed");
  return a;
}

int Publish(const Args& a) {
  using namespace mocam::dds;
  ParticipantOptions options;
  options.domain_id = a.domain;
  options.name = a.name.empty() ? AgentParticipantName(a.robot) : a.name;
  auto participant = Participant::Create(options);
  Writer<mocam::msg::RobotState> writer(participant, RobotStateTopic(a.robot),
                                        RobotStateQos().writer);
  if (a.wait_readers > 0 && !writer.WaitForMatched(static_cast<std::size_t>(a.wait_readers),
                                                   std::chrono::milliseconds(a.timeout_ms))) {
    std::fprintf(stderr, "no reader matched\n");
    return 1;
  }
  RobotStateSample s;
  s.robot_id = a.robot;
  s.role = RobotRole::kShadowee;
  s.run_id = a.run_id;
  s.incarnation = RandomIncarnation();
  std::printf("READY incarnation=%llu\n", static_cast<unsigned long long>(s.incarnation));
  std::fflush(stdout);
  long sent = 0;
  auto next = std::chrono::steady_clock::now();
  while (!g_stop && (a.count == 0 || sent < a.count)) {
    ++sent;
    s.sequence_number = static_cast<std::uint64_t>(sent);
    s.step = s.sequence_number;
    s.t = 0.01 * static_cast<double>(sent);
    s.position = {static_cast<double>(sent), 0.0};
    writer.Write(ToMessage(s));
    // Writer-side matching does not mean the reader has matched this writer yet; an
    // acknowledgment of the first sample does (the reader acknowledges matched writers only).
    if (sent == 1 && a.wait_readers > 0) {
      writer.WaitForAcknowledgments(std::chrono::milliseconds(a.timeout_ms));
      next = std::chrono::steady_clock::now();
    }
    next += std::chrono::milliseconds(a.period_ms);
    std::this_thread::sleep_until(next);
  }
  writer.WaitForAcknowledgments(std::chrono::milliseconds(5000));
  std::printf("DONE sent=%ld\n", sent);
  return 0;
}

int Subscribe(const Args& a) {
  using namespace mocam::dds;
  ParticipantOptions options;
  options.domain_id = a.domain;
  options.name = a.name.empty() ? "mocam/recorder" : a.name;
  auto participant = Participant::Create(options);
  std::mutex mutex;
  std::condition_variable done;
  long received = 0;
  long in_order = 0;
  std::uint64_t last_seq = 0;
  std::string sender;
  Reader<mocam::msg::RobotState>::Callbacks callbacks;
  callbacks.on_sample = [&](const mocam::msg::RobotState& m, const SampleMeta& meta) {
    std::lock_guard<std::mutex> lock(mutex);
    ++received;
    if (m.sequence_number() == last_seq + 1) ++in_order;
    last_seq = m.sequence_number();
    sender = meta.sender.value_or("?");
    done.notify_all();
  };
  Reader<mocam::msg::RobotState> reader(participant, RobotStateTopic(a.robot),
                                        RobotStateQos().reader, callbacks);
  std::printf("READY\n");
  std::fflush(stdout);
  std::unique_lock<std::mutex> lock(mutex);
  done.wait_for(lock, std::chrono::milliseconds(a.timeout_ms),
                [&] { return received >= a.count || g_stop; });
  std::printf("RECEIVED %ld (%ld in sequence) from %s\n", received, in_order, sender.c_str());
  return received >= a.count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  try {
    const Args a = Parse(argc, argv);
    if (a.mode == "publish") return Publish(a);
    if (a.mode == "subscribe") return Subscribe(a);
    throw std::invalid_argument("mode must be publish or subscribe");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_test_child: %s\n", e.what());
    return 2;
  }
}
