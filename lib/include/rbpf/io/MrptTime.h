#pragma once

#include <mrpt/core/Clock.h>

namespace rbpf::io {

/// Seconds since 1970 of an MRPT timestamp, negative before 1970. mrpt::Clock::toDouble (MRPT
/// 2.5) takes the 1601-to-1970 offset off in unsigned arithmetic, so a time before 1970 wraps to
/// about 1.8e12 s; CARMEN logs count from their own start and can begin below zero
/// (infinite-corridor's first scan is at -0.446 s). mrpt::Clock::fromDouble is right both ways.
double toSeconds(mrpt::Clock::time_point t);

}  // namespace rbpf::io
