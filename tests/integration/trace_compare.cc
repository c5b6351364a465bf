// mocam_trace_compare A.csv B.csv [--tolerance T]: the largest absolute difference between two
// traces with the same columns and rows (e.g. a distributed lock-step run and `mocam simulate`).
// Prints it per column kind and overall; exit 0 if every difference is ≤ T, 1 if not, 2 on bad
// input (different headers or row counts, unreadable files).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "common/io/io_error.h"
#include "common/io/trace_csv.h"

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--tolerance")) {
    std::fprintf(stderr, "usage: mocam_trace_compare A.csv B.csv [--tolerance T]\n");
    return 2;
  }
  const double tolerance = argc == 5 ? std::strtod(argv[4], nullptr) : 1e-9;
  try {
    const mocam::io::TraceTable a = mocam::io::ReadTraceCsv(argv[1]);
    const mocam::io::TraceTable b = mocam::io::ReadTraceCsv(argv[2]);
    if (a.header() != b.header()) {
      std::fprintf(stderr, "the traces have different columns\n");
      return 2;
    }
    if (a.num_rows() != b.num_rows()) {
      std::fprintf(stderr, "the traces have %zu and %zu rows\n", a.num_rows(), b.num_rows());
      return 2;
    }
    std::map<std::string, double> by_kind;  // column suffix after the robot id ("x", "L", ...)
    double worst = 0.0;
    std::string worst_column;
    for (std::size_t c = 0; c < a.num_columns(); ++c) {
      const std::string& name = a.header()[c];
      const std::string kind =
          name.substr(name.find('.') == std::string::npos ? 0 : name.find('.') + 1);
      for (std::size_t r = 0; r < a.num_rows(); ++r) {
        const double x = a.Column(c)[r];
        const double y = b.Column(c)[r];
        if (std::isnan(x) && std::isnan(y)) continue;  // empty cells (Ldot_dq of row 1)
        const double d = std::abs(x - y);
        if (!(d <= worst) || std::isnan(d)) {
          worst = std::isnan(d) ? INFINITY : d;
          worst_column = name;
        }
        by_kind[kind] = std::max(by_kind[kind], std::isnan(d) ? INFINITY : d);
      }
    }
    for (const auto& [kind, d] : by_kind) std::printf("  %-20s max |diff| %.3g\n", kind.c_str(), d);
    std::printf("rows %zu, columns %zu, max |diff| %.3g (%s), tolerance %.3g: %s\n", a.num_rows(),
                a.num_columns(), worst, worst_column.c_str(), tolerance,
                worst <= tolerance ? "equal" : "DIFFERENT");
    return worst <= tolerance ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mocam_trace_compare: %s\n", e.what());
    return 2;
  }
}
