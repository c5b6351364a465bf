// BagWriter → BagReader: every message, its timestamp and order, the definitions and QoS come
// back; a writer killed mid-transaction leaves everything up to its last commit.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/bag/bag.h"

namespace mocam::bag {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("mocam-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const char* const kStringMsg = "string data\n";

std::vector<std::uint8_t> Payload(int i) {
  // Not CDR: the bag stores opaque bytes; sizes vary, the first is empty.
  return std::vector<std::uint8_t>(static_cast<std::size_t>(i % 7), static_cast<std::uint8_t>(i));
}

TEST(BagRoundTrip, EveryMessageDefinitionAndQosComesBack) {
  const TempDir tmp("bag-round-trip");
  const fs::path dir = tmp.path() / "run";
  QosProfile reliable;
  reliable.history = 1;
  reliable.depth = 10;
  reliable.durability = 1;
  QosProfile best_effort;
  best_effort.reliability = 2;
  best_effort.deadline_ns = 1'500'000'000;
  best_effort.lifespan_ns = 0;
  {
    BagWriter w(dir, WriterOptions{7, 1'000'000'000'000});
    const int a = w.AddTopic({"/a", "std_msgs/msg/String", "cdr", {reliable}, "RIHS01_aa"},
                             {"std_msgs/msg/String", "ros2msg", kStringMsg, "RIHS01_aa"});
    const int b = w.AddTopic({"/b", "std_msgs/msg/String", "cdr", {}, ""},
                             {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
    w.AddOfferedQos(b, best_effort);
    w.AddOfferedQos(b, reliable);
    // Out of receive order on purpose: the reader walks in timestamp order.
    for (int i = 0; i < 30; ++i) {
      const std::vector<std::uint8_t> p = Payload(i);
      const std::int64_t t = 1'700'000'000'000'000'000 + (i % 2 == 0 ? i : 100 - i) * 1000;
      w.Write(i % 3 == 0 ? b : a, t, t - 5, p.data(), p.size());
    }
    EXPECT_EQ(w.messages_written(), 30u);
  }
  EXPECT_TRUE(fs::exists(dir / "run_0.db3"));
  EXPECT_TRUE(fs::exists(dir / "metadata.yaml"));
  EXPECT_FALSE(fs::exists(dir / "run_0.db3-wal"));

  const BagReader r(dir);
  const BagInfo& info = r.info();
  EXPECT_FALSE(info.from_database);
  EXPECT_EQ(info.version, 8);
  EXPECT_EQ(info.storage_identifier, "sqlite3");
  ASSERT_EQ(info.relative_file_paths, std::vector<std::string>{"run_0.db3"});
  EXPECT_EQ(info.message_count, 30u);
  ASSERT_EQ(info.topics.size(), 2u);
  EXPECT_EQ(info.topics[0].topic.name, "/a");
  EXPECT_EQ(info.topics[0].message_count, 20u);
  EXPECT_EQ(info.topics[1].topic.name, "/b");
  EXPECT_EQ(info.topics[1].message_count, 10u);
  EXPECT_EQ(info.topics[0].topic.type_description_hash, "RIHS01_aa");
  // Earliest: i = 0 (t0); latest: i = 1 (t0 + 99 µs).
  EXPECT_EQ(info.starting_time_ns, 1'700'000'000'000'000'000);
  EXPECT_EQ(info.duration_ns, 99'000);

  ASSERT_EQ(info.topics[0].topic.offered_qos.size(), 1u);
  EXPECT_EQ(info.topics[0].topic.offered_qos[0].depth, 10);
  EXPECT_EQ(info.topics[0].topic.offered_qos[0].durability, 1);
  EXPECT_EQ(info.topics[0].topic.offered_qos[0].deadline_ns, -1);
  ASSERT_EQ(info.topics[1].topic.offered_qos.size(), 2u);
  EXPECT_EQ(info.topics[1].topic.offered_qos[0].reliability, 2);
  EXPECT_EQ(info.topics[1].topic.offered_qos[0].deadline_ns, 1'500'000'000);
  EXPECT_EQ(info.topics[1].topic.offered_qos[0].lifespan_ns, 0);
  EXPECT_EQ(info.topics[1].topic.offered_qos[1].depth, 10);

  ASSERT_EQ(r.definitions().size(), 1u);
  const auto def = r.Definition("std_msgs/msg/String");
  ASSERT_TRUE(def.has_value());
  EXPECT_EQ(def->encoding, "ros2msg");
  EXPECT_EQ(def->text, kStringMsg);
  EXPECT_EQ(def->type_description_hash, "RIHS01_aa");
  EXPECT_FALSE(r.Definition("std_msgs/msg/Int32").has_value());
  EXPECT_EQ(r.TopicIndex("/b"), 1);
  EXPECT_FALSE(r.TopicIndex("/c").has_value());

  // Expected order: even i ascending (t = i µs), then odd i descending (t = 100 − i µs).
  std::vector<int> expected;
  for (int i = 0; i < 30; i += 2) expected.push_back(i);
  for (int i = 29; i > 0; i -= 2) expected.push_back(i);
  std::vector<int> seen;
  r.ForEach({}, [&](const Message& m) {
    const int i = expected[seen.size()];
    const std::int64_t t = 1'700'000'000'000'000'000 + (i % 2 == 0 ? i : 100 - i) * 1000;
    EXPECT_EQ(m.receive_ns, t) << i;
    EXPECT_EQ(m.publish_ns, 0) << i;
    EXPECT_EQ(m.topic, i % 3 == 0 ? 1 : 0) << i;
    EXPECT_EQ(m.data, Payload(i)) << i;
    seen.push_back(i);
    return true;
  });
  EXPECT_EQ(seen, expected);

  int only_b = 0;
  r.ForEach({1}, [&](const Message& m) {
    EXPECT_EQ(m.topic, 1);
    ++only_b;
    return true;
  });
  EXPECT_EQ(only_b, 10);
  int stopped = 0;
  r.ForEach({}, [&](const Message&) { return ++stopped < 3; });
  EXPECT_EQ(stopped, 3);
}

TEST(BagRoundTrip, RefusesAnExistingDirectory) {
  const TempDir tmp("bag-exists");
  try {
    BagWriter w(tmp.path());
    FAIL() << "no error";
  } catch (const BagError& e) {
    EXPECT_EQ(std::string(e.what()),
              tmp.path().string() + ": already exists (a bag is written into a new directory)");
  }
}

TEST(BagRoundTrip, EmptyBagOpens) {
  const TempDir tmp("bag-empty");
  const fs::path dir = tmp.path() / "empty";
  BagWriter w(dir);
  // Not closed: the constructor already left a metadata.yaml and an empty database.
  const BagReader r(dir);
  EXPECT_EQ(r.info().message_count, 0u);
  EXPECT_TRUE(r.info().topics.empty());
  EXPECT_EQ(r.info().starting_time_ns, 0);
}

// Names no ROS name has (YAML syntax, a line break, non-ASCII) still read back from
// metadata.yaml itself, not from the database.
TEST(BagRoundTrip, OddNamesSurviveMetadataYaml) {
  const TempDir tmp("bag-odd-names");
  const fs::path dir = tmp.path() / "odd";
  const std::vector<std::string> names = {"/a: b",      "- [x]", "#c",    "line\nbreak",
                                          "'q' \"dq\"", "/ü/θ",  " lead", "~"};
  {
    BagWriter w(dir);
    for (const std::string& name : names) {
      const int t = w.AddTopic({name, "pkg/msg/T: x", "cdr", {}, "RIHS01_: #"}, {});
      const std::uint8_t byte = 7;
      w.Write(t, 5, 0, &byte, 1);
    }
  }
  const BagReader r(dir);
  EXPECT_FALSE(r.info().from_database);
  ASSERT_EQ(r.info().topics.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(r.info().topics[i].topic.name, names[i]);
    EXPECT_EQ(r.info().topics[i].topic.type, "pkg/msg/T: x");
    EXPECT_EQ(r.info().topics[i].topic.type_description_hash, "RIHS01_: #");
    EXPECT_EQ(r.info().topics[i].message_count, 1u);
  }
  EXPECT_TRUE(r.definitions().empty());
}

// A reader of the bag being written (`mocam bag info` during a run) sees the last commit, and
// the writer still closes cleanly while it holds the bag open.
TEST(BagRoundTrip, ReadWhileWriting) {
  const TempDir tmp("bag-live");
  const fs::path dir = tmp.path() / "live";
  BagWriter w(dir, WriterOptions{1'000'000, 1'000'000'000'000});
  const int t = w.AddTopic({"/l", "std_msgs/msg/String", "cdr", {}, ""},
                           {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
  const std::uint8_t byte = 1;
  for (int i = 0; i < 4; ++i) w.Write(t, i, 0, &byte, 1);
  w.Commit();
  w.Write(t, 4, 0, &byte, 1);  // not committed: invisible
  {
    const BagReader live(dir);
    EXPECT_EQ(live.info().message_count, 4u);
    EXPECT_NO_THROW(w.Close());
    int n = 0;
    live.ForEach({}, [&](const Message&) { return ++n > 0; });
    EXPECT_EQ(n, 5);  // the reader's next read sees the final commit
  }
  const BagReader after(dir);
  EXPECT_EQ(after.info().message_count, 5u);
  EXPECT_FALSE(after.info().from_database);
}

// The child writes 3 commits of 10 messages, then 5 more uncommitted, tells the parent through a
// pipe, and waits to be killed; the parent SIGKILLs it and opens the bag.
TEST(BagKill, KeepsEverythingUpToTheLastCommit) {
  const TempDir tmp("bag-kill");
  const fs::path dir = tmp.path() / "killed";
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    BagWriter w(dir, WriterOptions{1'000'000, 1'000'000'000'000});
    const int t = w.AddTopic({"/k", "std_msgs/msg/String", "cdr", {}, ""},
                             {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
    const std::vector<std::uint8_t> p(64, 0xab);
    for (int i = 0; i < 35; ++i) {
      w.Write(t, 1000 + i, 0, p.data(), p.size());
      if (i % 10 == 9) w.Commit();
    }
    const char ready = 'r';
    if (::write(fds[1], &ready, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  ::close(fds[1]);
  char ready = 0;
  ASSERT_EQ(::read(fds[0], &ready, 1), 1);
  ::close(fds[0]);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));

  const BagReader r(dir);
  EXPECT_FALSE(r.info().from_database);  // metadata.yaml of the last commit matches
  EXPECT_EQ(r.info().message_count, 30u);
  ASSERT_EQ(r.info().topics.size(), 1u);
  EXPECT_EQ(r.info().topics[0].message_count, 30u);
  EXPECT_EQ(r.info().starting_time_ns, 1000);
  EXPECT_EQ(r.info().duration_ns, 29);
  std::int64_t next = 1000;
  r.ForEach({}, [&](const Message& m) {
    EXPECT_EQ(m.receive_ns, next++);
    EXPECT_EQ(m.data.size(), 64u);
    return true;
  });
  EXPECT_EQ(next, 1030);

  // Without metadata.yaml the database alone tells the same.
  fs::remove(dir / "metadata.yaml");
  const BagReader again(dir);
  EXPECT_TRUE(again.info().from_database);
  EXPECT_EQ(again.info().message_count, 30u);
  EXPECT_EQ(again.info().duration_ns, 29);
}

// The child writes without pause, committing every 10 messages, and is killed at whatever it
// is doing (inside a transaction, a COMMIT, the rewrite of metadata.yaml): the bag opens and
// holds a whole number of commits, each message intact and in order.
TEST(BagKill, AtAnyPointLeavesWholeCommits) {
  const TempDir tmp("bag-kill-any");
  for (int round = 0; round < 5; ++round) {
    const fs::path dir = tmp.path() / ("killed" + std::to_string(round));
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      BagWriter w(dir, WriterOptions{10, 1'000'000'000'000});
      const int t = w.AddTopic({"/k", "std_msgs/msg/String", "cdr", {}, ""},
                               {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
      for (std::int64_t i = 0;; ++i) {
        std::vector<std::uint8_t> p(static_cast<std::size_t>(8 + i % 200),
                                    static_cast<std::uint8_t>(i));
        w.Write(t, i, 0, p.data(), p.size());
        if (i == 25) {
          const char ready = 'r';
          if (::write(fds[1], &ready, 1) != 1) ::_exit(3);
        }
      }
    }
    ::close(fds[1]);
    char ready = 0;
    ASSERT_EQ(::read(fds[0], &ready, 1), 1);
    ::close(fds[0]);
    ::usleep(static_cast<useconds_t>(2000 + 3000 * round));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));

    const BagReader r(dir);
    const std::uint64_t n = r.info().message_count;
    EXPECT_GE(n, 20u) << round;
    EXPECT_EQ(n % 10, 0u) << round;
    std::int64_t next = 0;
    r.ForEach({}, [&](const Message& m) {
      EXPECT_EQ(m.receive_ns, next);
      EXPECT_EQ(m.data, std::vector<std::uint8_t>(static_cast<std::size_t>(8 + next % 200),
                                                  static_cast<std::uint8_t>(next)));
      ++next;
      return true;
    });
    EXPECT_EQ(static_cast<std::uint64_t>(next), n) << round;
  }
}

// Two databases in one directory (a split bag, here without metadata.yaml): topics matched by
// name across files, messages merged in timestamp order.
TEST(BagRoundTrip, FilesOfASplitBagMergeInTimeOrder) {
  const TempDir tmp("bag-split");
  const std::vector<std::uint8_t> p(4, 0);
  for (int part = 0; part < 2; ++part) {
    BagWriter w(tmp.path() / ("part" + std::to_string(part)));
    const int own =
        w.AddTopic({"/only" + std::to_string(part), "std_msgs/msg/String", "cdr", {}, ""},
                   {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
    const int shared = w.AddTopic({"/shared", "std_msgs/msg/String", "cdr", {}, ""},
                                  {"std_msgs/msg/String", "ros2msg", kStringMsg, ""});
    for (int i = 0; i < 5; ++i) w.Write(i % 2 == 0 ? shared : own, 10 * i + part, 0, p.data(), 4);
  }
  const fs::path bag = tmp.path() / "split";
  fs::create_directories(bag);
  fs::rename(tmp.path() / "part0/part0_0.db3", bag / "split_0.db3");
  fs::rename(tmp.path() / "part1/part1_0.db3", bag / "split_1.db3");
  const BagReader r(bag);
  EXPECT_TRUE(r.info().from_database);
  EXPECT_EQ(r.info().relative_file_paths, (std::vector<std::string>{"split_0.db3", "split_1.db3"}));
  EXPECT_EQ(r.info().message_count, 10u);
  ASSERT_EQ(r.info().topics.size(), 3u);
  EXPECT_EQ(r.info().topics[0].topic.name, "/only0");
  EXPECT_EQ(r.info().topics[1].topic.name, "/shared");
  EXPECT_EQ(r.info().topics[1].message_count, 6u);
  EXPECT_EQ(r.info().topics[2].topic.name, "/only1");
  EXPECT_EQ(r.info().starting_time_ns, 0);
  EXPECT_EQ(r.info().duration_ns, 41);
  std::vector<std::int64_t> times;
  std::vector<int> topics;
  r.ForEach({}, [&](const Message& m) {
    times.push_back(m.receive_ns);
    topics.push_back(m.topic);
    return true;
  });
  EXPECT_EQ(times, (std::vector<std::int64_t>{0, 1, 10, 11, 20, 21, 30, 31, 40, 41}));
  EXPECT_EQ(topics, (std::vector<int>{1, 1, 0, 2, 1, 1, 0, 2, 1, 1}));
  int shared = 0;
  r.ForEach({1}, [&](const Message& m) {
    EXPECT_EQ(m.topic, 1);
    ++shared;
    return true;
  });
  EXPECT_EQ(shared, 6);
}

}  // namespace
}  // namespace mocam::bag
