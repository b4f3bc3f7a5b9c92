#include <rbpf/run/ResourceUsage.h>

#include <sys/resource.h>

namespace rbpf::run {

ResourceUsage currentResourceUsage() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    ResourceUsage r;
    r.cpu_seconds = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                    1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    r.peak_rss_bytes = static_cast<std::size_t>(u.ru_maxrss) * 1024u;  // Linux: kilobytes
    return r;
}

}  // namespace rbpf::run
