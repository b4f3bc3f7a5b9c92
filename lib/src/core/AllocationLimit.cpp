#include <rbpf/core/AllocationLimit.h>

#include <cstdlib>
#include <new>

namespace rbpf {

namespace {
thread_local std::size_t t_limit = 0;    // 0: no bound
thread_local std::size_t t_refused = 0;  // the last refused size under the innermost limit
}  // namespace

AllocationLimit::AllocationLimit(std::size_t max_bytes)
    : previous_(t_limit), previous_refused_(t_refused) {
    t_limit = max_bytes;
    t_refused = 0;
}

AllocationLimit::~AllocationLimit() {
    t_limit = previous_;
    t_refused = previous_refused_;
}

std::size_t AllocationLimit::current() { return t_limit; }

std::size_t AllocationLimit::refused() const { return t_refused; }

void AllocationLimit::noteRefused(std::size_t size) { t_refused = size; }

}  // namespace rbpf

// The allocation functions' view (BoundedAllocation.cpp), by C names they can reference weakly:
// an executable that links them but not rbpf-core (the sanitizer build links them into every
// target) then has no bound.
extern "C" std::size_t rbpf_allocation_limit() { return rbpf::AllocationLimit::current(); }
extern "C" void rbpf_allocation_refused(std::size_t size) {
    rbpf::AllocationLimit::noteRefused(size);
}
