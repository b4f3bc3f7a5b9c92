#include <rbpf/run/ResourceUsage.h>

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace rbpf::run {

namespace {

/// VmHWM of /proc/self/status in bytes, 0 when it cannot be read. It is this program's own
/// peak: the kernel starts it afresh at exec, while getrusage's ru_maxrss keeps the peak of
/// the process before exec, which for a run `rbpf bench` starts is the bench's own size (the
/// child is forked from it).
std::size_t peakOfThisProgram() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmHWM:") {
            std::size_t kib = 0;
            if (status >> kib) return kib * 1024u;
            return 0;
        }
        status.ignore(4096, '\n');
    }
    return 0;
}

}  // namespace

ResourceUsage currentResourceUsage() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    ResourceUsage r;
    r.cpu_seconds = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                    1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    r.peak_rss_bytes = peakOfThisProgram();
    if (r.peak_rss_bytes == 0)
        r.peak_rss_bytes = static_cast<std::size_t>(u.ru_maxrss) * 1024u;  // Linux: kilobytes
    return r;
}

}  // namespace rbpf::run
