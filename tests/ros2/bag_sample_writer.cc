// Writes the bag that read_bag_check.cmake reads with the independent reader (read_bag.js):
// BagWriter, two topics, hand-made little-endian CDR, the definitions embedded.
//   bag_sample_writer BAG_DIR   (BAG_DIR must not exist)
// The values are those read_bag_check.cmake expects; change both together.

#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "common/bag/bag.h"

namespace {

// CDR_LE: the 4-byte encapsulation header, then members aligned to their size from its end.
class Cdr {
 public:
  Cdr() : bytes_{0x00, 0x01, 0x00, 0x00} {}
  void Align(std::size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
  }
  template <typename T>
  void Put(T value) {
    Align(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the test host is little-endian, as CDR_LE
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: bag_sample_writer BAG_DIR\n";
    return 2;
  }
  try {
    namespace bag = mocam::bag;
    bag::BagWriter w(argv[1], bag::WriterOptions{2, 1'000'000'000});
    bag::QosProfile qos;
    qos.depth = 10;
    const int chatter = w.AddTopic({"/chatter", "std_msgs/msg/String", "cdr", {qos}, ""},
                                   {"std_msgs/msg/String", "ros2msg", "string data\n", ""});
    // A nested type: alignment of float64 after int32, a fixed array, a nested message.
    const std::string sample_msg =
        "int32 count\n"
        "float64 value\n"
        "string label\n"
        "int64[2] pair\n"
        "mocam_test/Inner inner\n"
        "================================================================================\n"
        "MSG: mocam_test/Inner\n"
        "uint8 flag\n"
        "float32 ratio\n";
    const int sample = w.AddTopic({"/sample", "mocam_test/msg/Sample", "cdr", {}, ""},
                                  {"mocam_test/msg/Sample", "ros2msg", sample_msg, ""});
    const std::int64_t t0 = 1'700'000'000'000'000'000;
    for (int i = 0; i < 3; ++i) {
      Cdr c;
      c.PutString("hello " + std::to_string(i));
      w.Write(chatter, t0 + i * 1'000'000, 0, c.bytes().data(), c.bytes().size());
    }
    for (int i = 0; i < 2; ++i) {
      Cdr c;
      c.Put<std::int32_t>(7 + i);
      c.Put<double>(0.25 * (i + 1));
      c.PutString(i == 0 ? "first" : "second");
      c.Put<std::int64_t>(-5'000'000'000LL * (i + 1));
      c.Put<std::int64_t>(42);
      c.Put<std::uint8_t>(static_cast<std::uint8_t>(i));
      c.Put<float>(1.5f);
      w.Write(sample, t0 + 500'000 + i * 1'000'000, 0, c.bytes().data(), c.bytes().size());
    }
    // No embedded definition: read_bag.js needs --msg tests/ros2/msg (Twist uses Vector3).
    const int twist = w.AddTopic({"/twist", "geometry_msgs/msg/Twist", "cdr", {}, ""}, {});
    Cdr c;
    for (double v : {1.0, -2.0, 0.5, 0.0, 0.0, 0.125}) c.Put<double>(v);
    w.Write(twist, t0 + 3'000'000, 0, c.bytes().data(), c.bytes().size());
    w.Close();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
