// Wall-clock timing of a computation, for the "seconds" fields of summaries and sidecars.
#pragma once

#include <chrono>

namespace mfstab {

using Clock = std::chrono::steady_clock;

/// Seconds of wall time since t0.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace mfstab
