#include "common/dds/run_settings.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace mocam::dds {

const char* ToString(RunMode mode) {
  switch (mode) {
    case RunMode::kLockstep:
      return "lockstep";
    case RunMode::kRealtime:
      return "realtime";
  }
  return "unknown";
}

std::vector<std::string> ValidateRunSettings(const RunSettings& run) {
  std::vector<std::string> errors;
  auto positive = [&](const char* field, double v) {
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream os;
      os << field << " = " << v << ": must be finite and > 0";
      errors.push_back(os.str());
    }
  };
  if (run.mode != RunMode::kLockstep && run.mode != RunMode::kRealtime) {
    errors.push_back("mode = " + std::to_string(static_cast<int>(run.mode)) +
                     ": must be lockstep (0) or realtime (1)");
  }
  positive("control_rate_hz", run.control_rate_hz);
  positive("time_scale", run.time_scale);
  if (run.stale_timeout.count() <= 0 ||
      run.stale_timeout.count() > std::numeric_limits<std::uint32_t>::max()) {
    errors.push_back("stale_timeout_ms = " + std::to_string(run.stale_timeout.count()) +
                     ": must be in [1, 4294967295]");
  }
  return errors;
}

}  // namespace mocam::dds
