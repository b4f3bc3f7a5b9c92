// AllocationLimit bounds single allocations on its own thread while alive: through operator new
// (std::string, std::vector) and through mrpt::aligned_malloc (MRPT's aligned containers, a
// scan's ranges), which is how a corrupt length in a rawlog record is refused.
#include <rbpf/core/AllocationLimit.h>

#include <gtest/gtest.h>
#include <mrpt/core/aligned_allocator.h>

#include <new>
#include <string>
#include <thread>
#include <vector>

namespace rbpf {
namespace {

TEST(AllocationLimit, RefusesLargerAllocationsOnItsThreadWhileAlive) {
#ifdef __SANITIZE_ADDRESS__
    GTEST_SKIP() << "AddressSanitizer's operator new comes before rbpf-core's";
#endif
    using AlignedFloats = std::vector<float, mrpt::aligned_allocator_cpp11<float>>;
    constexpr std::size_t kMiB = 1u << 20;
    std::string text;
    std::vector<char> bytes;
    AlignedFloats floats;
    {
        const AllocationLimit limit(kMiB);
        EXPECT_EQ(AllocationLimit::current(), kMiB);
        EXPECT_THROW(text.resize(2 * kMiB), std::bad_alloc);
        EXPECT_THROW(bytes.resize(2 * kMiB), std::bad_alloc);
        EXPECT_THROW(floats.resize(kMiB), std::bad_alloc);  // 4 MiB
        EXPECT_NO_THROW(text.resize(kMiB / 2));
        EXPECT_NO_THROW(floats.resize(1000));
        bool other_thread_allocated = false;
        std::thread([&] {
            std::string other(4 * kMiB, 'x');
            other_thread_allocated = other.size() == 4 * kMiB;
        }).join();
        EXPECT_TRUE(other_thread_allocated);
        {
            const AllocationLimit inner(2 * kMiB);
            EXPECT_NO_THROW(bytes.resize(kMiB + 1));
        }
        EXPECT_EQ(AllocationLimit::current(), kMiB);  // the outer bound again
    }
    EXPECT_EQ(AllocationLimit::current(), 0u);
    EXPECT_NO_THROW(text.resize(4 * kMiB));
    EXPECT_NO_THROW(floats.resize(kMiB));
}

}  // namespace
}  // namespace rbpf
