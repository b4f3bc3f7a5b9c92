#include <rbpf/io/MrptTime.h>

#include <cstdint>

namespace rbpf::io {

double toSeconds(mrpt::Clock::time_point t) {
    static const auto epoch = mrpt::Clock::fromDouble(0.0).time_since_epoch().count();
    // The difference in 100 ns ticks is signed: times before 1970 come out negative. A corrupt
    // record's time can be so far off that the difference overflows: then in floating point.
    const std::int64_t ticks = t.time_since_epoch().count();
    std::int64_t since_1970 = 0;
    if (__builtin_sub_overflow(ticks, static_cast<std::int64_t>(epoch), &since_1970))
        return (static_cast<double>(ticks) - static_cast<double>(epoch)) * 1e-7;
    return static_cast<double>(since_1970) * 1e-7;
}

}  // namespace rbpf::io
