// The allocation functions every program linking rbpf-core uses, each checking the thread's
// AllocationLimit first (core/AllocationLimit.h):
// - the global operator new and new[], plain and aligned: otherwise the standard library's
//   (malloc or aligned_alloc, the new-handler loop, bad_alloc); operator delete stays the
//   library's, which frees both;
// - mrpt::aligned_malloc, which MRPT's aligned containers (a scan's ranges) allocate through:
//   otherwise MRPT's own (aligned_alloc of the size rounded up to the alignment), freed by
//   mrpt::aligned_free. It takes precedence over libmrpt-core's because rbpf-core comes first
//   in the link order.
// The nothrow forms stay the library's; they call these. Its own file so the fuzz targets can
// link it into their executables, where AddressSanitizer's operator new would otherwise come
// first.
#include <cstddef>
#include <cstdlib>
#include <new>

// In rbpf-core (AllocationLimit.cpp); weak, so a program without rbpf-core has no bound.
extern "C" std::size_t rbpf_allocation_limit() __attribute__((weak));
extern "C" void rbpf_allocation_refused(std::size_t size) __attribute__((weak));

namespace {

void checkLimit(std::size_t size) {
    const std::size_t limit = rbpf_allocation_limit ? rbpf_allocation_limit() : 0;
    if (limit != 0 && size > limit) {
        if (rbpf_allocation_refused) rbpf_allocation_refused(size);
        throw std::bad_alloc();
    }
}

void* allocate(std::size_t size, std::size_t alignment) {
    checkLimit(size);
    if (size == 0) size = 1;
    for (;;) {
        void* p = nullptr;
        if (alignment <= alignof(std::max_align_t)) {
            p = std::malloc(size);
        } else {
            const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
            p = std::aligned_alloc(alignment, rounded);
        }
        if (p) return p;
        const std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size, 0); }
void* operator new[](std::size_t size) { return allocate(size, 0); }
void* operator new(std::size_t size, std::align_val_t alignment) {
    return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
    return allocate(size, static_cast<std::size_t>(alignment));
}

namespace mrpt {
void* aligned_malloc(std::size_t size, std::size_t alignment);
}

void* mrpt::aligned_malloc(std::size_t size, std::size_t alignment) {
    checkLimit(size);
    if (alignment != 0 && size % alignment != 0) size = (size / alignment + 1) * alignment;
    return std::aligned_alloc(alignment, size);
}
