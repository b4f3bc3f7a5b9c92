#pragma once

// The tests that check how fast something happens (frame rates, pacing, time stamps) assert the
// figures of an ordinary build. Under AddressSanitizer (tests/sanitizers/run.sh) every program runs
// several times slower and the machine is loaded by the other sanitized tests, so those checks
// widen their margins by this factor there; everything else they check stays the same.

// (Global: the GUI tests' own namespace rbpf::gui::test would make rbpf::test ambiguous there.)
#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kTimingSlack = 10.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr double kTimingSlack = 10.0;
#else
inline constexpr double kTimingSlack = 1.0;
#endif
#else
inline constexpr double kTimingSlack = 1.0;
#endif
