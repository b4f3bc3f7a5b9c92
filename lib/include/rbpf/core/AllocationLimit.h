#pragma once
// A bound on single allocations for code that sizes its buffers from untrusted input and is not
// ours to change: MRPT's deserialization reads a string's or an array's length from the file
// and allocates (and zero-fills) it before reading a byte of it, so one corrupt length in a
// rawlog asks for gigabytes (io/RawlogSource.cpp). While an AllocationLimit is alive on a
// thread, any single allocation through operator new on that thread larger than its bound
// throws std::bad_alloc at once, before any memory is taken.
//
// It works through rbpf-core's replacement of the global operator new (BoundedAllocation.cpp),
// which every program linking rbpf-core uses. Under AddressSanitizer the sanitizer's runtime
// comes first, so the sanitizer and fuzz builds link the replacement into every executable
// instead (CMakeLists.txt, tests/fuzz/CMakeLists.txt).
#include <cstddef>

namespace rbpf {

class AllocationLimit {
   public:
    explicit AllocationLimit(std::size_t max_bytes);
    ~AllocationLimit();
    AllocationLimit(const AllocationLimit&) = delete;
    AllocationLimit& operator=(const AllocationLimit&) = delete;

    /// The bound in force on this thread (0: none).
    static std::size_t current();
    /// The size of the last allocation refused on this thread while this limit was alive (0:
    /// none); callers whose bad_alloc gets wrapped in another exception on the way (MRPT's
    /// deserialization does that) can still tell why they failed.
    std::size_t refused() const;
    /// Records a refusal (the allocation functions call it as they throw).
    static void noteRefused(std::size_t size);

   private:
    std::size_t previous_;
    std::size_t previous_refused_;
};

}  // namespace rbpf
