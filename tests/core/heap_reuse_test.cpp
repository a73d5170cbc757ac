#include <catch2/catch.hpp>

#include <vector>

#include "granpress/core/heap_reuse.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

using namespace granpress;

// What the DEM engine's rebuilds rely on: a block of a few MiB, freed, stays in the process (from
// the heap, not a mapping of its own, and not trimmed away), so the next one does not fault its
// pages in again. Only where glibc's allocator is the one in use (not under AddressSanitizer).
TEST_CASE("reuse_freed_heap keeps a freed block of a few MiB in the heap", "[core]") {
#if defined(M_MMAP_THRESHOLD) && defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33) && \
    !defined(__SANITIZE_ADDRESS__)
    reuse_freed_heap();
    constexpr std::size_t block = 8u << 20;  // above glibc's default mapping threshold (128 KiB)
    const struct mallinfo2 before = mallinfo2();
    {
        std::vector<char> store(block, 1);
        const struct mallinfo2 held = mallinfo2();
        CHECK(held.hblks == before.hblks);  // not a mapping of its own
        CHECK(held.uordblks >= before.uordblks + block);
    }
    const struct mallinfo2 after = mallinfo2();
    CHECK(after.fordblks >= block);  // freed, still in the process for the next one
#else
    reuse_freed_heap();  // no such settings here: the call is allowed and does nothing
    SUCCEED("glibc's allocator is not in use");
#endif
}
