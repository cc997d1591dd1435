// SPDX-License-Identifier: Apache-2.0
/// @file
/// Elapsed wall-clock time of a piece of work, for the time fields of the
/// Summaries and timing reports.
#pragma once

#include <chrono>

namespace aerolpv {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed since `t0` on the steady clock.
inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace aerolpv
