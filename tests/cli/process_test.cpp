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
    // 180 MB in blocks below the mmap threshold, so they come from the main
    // heap. Freed, they merge into its top, which glibc's default policy
    // gives back to the system once it passes 64 MB at most (what free
    // holes already in the heap take of the blocks cannot bring it under).
    constexpr std::size_t kBlock = 60 * 1024, kBlocks = 3000;
    std::vector<void*> blocks(kBlocks);
    for (void*& b : blocks) {
        b = std::malloc(kBlock);
        ASSERT_NE(b, nullptr);
        static_cast<char*>(b)[0] = 1;
    }
    const std::size_t heldWhileUsed = mallinfo2().arena;
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
    EXPECT_EQ(mallinfo2().arena, heldWhileUsed) << "freed heap memory was given back to the system";
#endif
}

}  // namespace
