#pragma once
// Wall-clock timing of the phases that the diagnostics and benchmarks report.
#include <chrono>

#include "common/types.hpp"

namespace vesicle {

using Clock = std::chrono::steady_clock;

/// Seconds elapsed since `start`.
inline Real seconds_since(Clock::time_point start) {
  return std::chrono::duration<Real>(Clock::now() - start).count();
}

}  // namespace vesicle
