#include <rbpf/io/MrptTime.h>

#include <cstdint>

namespace rbpf::io {

double toSeconds(mrpt::Clock::time_point t) {
    static const auto epoch = mrpt::Clock::fromDouble(0.0).time_since_epoch().count();
    // The difference in 100 ns ticks is signed: times before 1970 come out negative.
    return static_cast<double>(static_cast<std::int64_t>(t.time_since_epoch().count()) - epoch) *
           1e-7;
}

}  // namespace rbpf::io
