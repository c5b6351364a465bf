// mocam_bag_check BAG [--trace TRACE.csv] [--expect TOPIC=TYPE]... [--lockstep]: checks a bag a
// run recorded (docs/OUTPUTS.md, "The bag"). Every message decodes as its topic's type
// (dds::FromCdr); every --expect topic is there with that type and at least one message; with
// --lockstep every robot state topic holds each committed step from 0 to its last without a
// gap; with --trace every row's robot positions are the x, y of that robot's RobotState at the
// row's t, to the bit; with --sequences no state is missing: each robot's states carry its
// writer's sequence numbers 1, 2, … (per incarnation), so those up to the largest in the bag
// were published, and each must be in it (tests/bench/scale.sh: "published" and "lost").
// Prints the topics and counts; exit 0 if all holds, 1 if not, 2 on bad input.

#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/bag/bag.h"
#include "common/dds/cdr_codec.h"
#include "common/io/io_error.h"
#include "common/io/trace_csv.h"

namespace {

using mocam::bag::Message;

template <typename Msg>
bool Decodes(const Message& m) {
  Msg out;
  return mocam::dds::FromCdr(m.data.data(), m.data.size(), &out);
}

bool DecodesAs(const std::string& type, const Message& m) {
  if (type == "mocam/msg/RobotState") return Decodes<mocam::msg::RobotState>(m);
  if (type == "mocam/msg/Scenario") return Decodes<mocam::msg::Scenario>(m);
  if (type == "mocam/msg/RunControl") return Decodes<mocam::msg::RunControl>(m);
  if (type == "mocam/msg/ProcessStatus") return Decodes<mocam::msg::ProcessStatus>(m);
  if (type == "geometry_msgs/msg/Twist") return Decodes<geometry_msgs::msg::Twist>(m);
  if (type == "geometry_msgs/msg/TwistStamped") return Decodes<geometry_msgs::msg::TwistStamped>(m);
  if (type == "geometry_msgs/msg/PoseStamped") return Decodes<geometry_msgs::msg::PoseStamped>(m);
  if (type == "nav_msgs/msg/Odometry") return Decodes<nav_msgs::msg::Odometry>(m);
  return false;
}

struct XY {
  double x, y;
};

int failures = 0;
void Fail(const std::string& what) {
  std::fprintf(stderr, "FAIL: %s\n", what.c_str());
  ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: mocam_bag_check BAG [--trace TRACE.csv] [--expect TOPIC=TYPE]... "
                 "[--lockstep] [--sequences]\n");
    return 2;
  }
  const std::string bag_path = argv[1];
  std::string trace_path;
  bool lockstep = false;
  bool sequences = false;
  std::map<std::string, std::string> expected;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trace" && i + 1 < argc) {
      trace_path = argv[++i];
    } else if (a == "--lockstep") {
      lockstep = true;
    } else if (a == "--sequences") {
      sequences = true;
    } else if (a == "--expect" && i + 1 < argc) {
      const std::string e = argv[++i];
      const auto eq = e.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--expect %s: not TOPIC=TYPE\n", e.c_str());
        return 2;
      }
      expected[e.substr(0, eq)] = e.substr(eq + 1);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  try {
    const mocam::bag::BagReader reader(bag_path);
    const auto& info = reader.info();
    std::printf("%s: %llu messages, %zu topics%s\n", bag_path.c_str(),
                static_cast<unsigned long long>(info.message_count), info.topics.size(),
                info.from_database ? " (read from the database)" : "");
    for (const auto& t : info.topics) {
      std::printf("  %-40s %-28s %llu\n", t.topic.name.c_str(), t.topic.type.c_str(),
                  static_cast<unsigned long long>(t.message_count));
      if (!reader.Definition(t.topic.type)) Fail(t.topic.type + ": no embedded definition");
    }
    for (const auto& [name, type] : expected) {
      const auto index = reader.TopicIndex(name);
      if (!index) {
        Fail("no topic " + name);
        continue;
      }
      const auto& t = info.topics[static_cast<std::size_t>(*index)];
      if (t.topic.type != type) Fail(name + " has type " + t.topic.type + ", not " + type);
      if (t.message_count == 0) Fail(name + ": no message");
    }
    // robot id -> t -> position; robot id -> committed steps
    std::map<std::string, std::map<double, XY>> states;
    std::map<std::string, std::set<std::uint64_t>> steps;
    // (robot id, incarnation) -> sequence numbers
    std::map<std::pair<std::string, std::uint64_t>, std::set<std::uint64_t>> seqs;
    std::uint64_t decoded = 0;
    std::uint64_t undecoded = 0;
    reader.ForEach({}, [&](const Message& m) {
      const auto& type = info.topics[static_cast<std::size_t>(m.topic)].topic.type;
      if (!DecodesAs(type, m)) {
        if (undecoded++ < 5) {
          Fail("a message of " + info.topics[static_cast<std::size_t>(m.topic)].topic.name +
               " does not decode as " + type);
        }
        return true;
      }
      ++decoded;
      if (type == "mocam/msg/RobotState") {
        mocam::msg::RobotState s;
        mocam::dds::FromCdr(m.data.data(), m.data.size(), &s);
        const std::string id = s.robot_id().to_string();
        if (info.topics[static_cast<std::size_t>(m.topic)].topic.name !=
            "/mocam/robot/" + id + "/state") {
          Fail("a state of " + id + " on " +
               info.topics[static_cast<std::size_t>(m.topic)].topic.name);
        }
        states[id][s.t()] = {s.x(), s.y()};
        steps[id].insert(s.step());
        seqs[{id, s.incarnation()}].insert(s.sequence_number());
      }
      return true;
    });
    std::printf("decoded %llu of %llu messages\n", static_cast<unsigned long long>(decoded),
                static_cast<unsigned long long>(decoded + undecoded));
    if (undecoded > 0) Fail(std::to_string(undecoded) + " messages do not decode");
    if (decoded != info.message_count) Fail("the walk does not see every message of the info");
    if (lockstep) {
      for (const auto& [id, s] : steps) {
        const std::uint64_t last = *s.rbegin();
        if (s.size() != last + 1) {
          Fail(id + ": " + std::to_string(s.size()) + " distinct steps of 0.." +
               std::to_string(last) + " (a gap)");
        }
        std::printf("  %s: steps 0..%llu\n", id.c_str(), static_cast<unsigned long long>(last));
      }
    }
    if (sequences) {
      std::uint64_t published = 0;
      std::uint64_t in_bag = 0;
      for (const auto& [key, s] : seqs) {
        published += *s.rbegin();
        in_bag += s.size();
      }
      std::printf("states: %zu robots, published %llu, in the bag %llu, lost %llu\n", steps.size(),
                  static_cast<unsigned long long>(published),
                  static_cast<unsigned long long>(in_bag),
                  static_cast<unsigned long long>(published - in_bag));
      if (in_bag != published) Fail(std::to_string(published - in_bag) + " states lost");
    }
    if (!trace_path.empty()) {
      const mocam::io::TraceTable trace = mocam::io::ReadTraceCsv(trace_path);
      std::vector<std::string> ids;
      for (const std::string& h : trace.header()) {
        if (h.size() > 2 && h.compare(h.size() - 2, 2, ".x") == 0)
          ids.push_back(h.substr(0, h.size() - 2));
      }
      if (ids.empty()) Fail(trace_path + ": no robot columns");
      const auto& t = trace.Column("t");
      std::size_t matched = 0;
      std::size_t missing = 0;
      for (std::size_t r = 0; r < trace.num_rows(); ++r) {
        for (const std::string& id : ids) {
          const std::map<double, XY>& robot = states[id];
          const auto at = robot.find(t[r]);
          const bool same = at != robot.end() && at->second.x == trace.Column(id + ".x")[r] &&
                            at->second.y == trace.Column(id + ".y")[r];
          if (same) {
            ++matched;
          } else if (missing++ < 5) {
            Fail("row " + std::to_string(r) + " t = " + std::to_string(t[r]) + ": " + id +
                 (at == robot.end() ? " has no state at t in the bag" : "'s position differs"));
          }
        }
      }
      if (missing > 0) Fail(std::to_string(missing) + " trace positions not in the bag");
      std::printf("trace: %zu rows × %zu robots, %zu positions found in the bag\n",
                  trace.num_rows(), ids.size(), matched);
    }
  } catch (const mocam::bag::BagError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const mocam::io::IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (failures > 0) {
    std::fprintf(stderr, "%d failures\n", failures);
    return 1;
  }
  std::printf("bag check passed\n");
  return 0;
}
