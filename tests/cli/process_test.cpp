// The allocator policy cgem-media starts with: memory a render frees stays in
// the process for its next allocations instead of going back to the system.
#include "cli/process.hpp"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <vector>

namespace {

TEST(Process, FreedHeapMemoryStaysInTheProcess) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ASan's allocator replaces glibc's, whose policy this is";
#else
    cgem::cli::keepFreedHeapMemory();
    // 72 MB in blocks below the mmap threshold, so they come from the main
    // heap: freed, they merge into its top, which glibc's default policy
    // trims back to the system once it passes 64 MB at most.
    constexpr std::size_t kBlock = 60 * 1024, kBlocks = 1200;
    std::vector<void*> blocks(kBlocks);
    for (void*& b : blocks) {
        b = std::malloc(kBlock);
        ASSERT_NE(b, nullptr);
        static_cast<char*>(b)[0] = 1;
    }
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
    EXPECT_GE(mallinfo2().keepcost, kBlock * kBlocks * 9 / 10) << "the freed top of the heap was given back";
#endif
}

}  // namespace
