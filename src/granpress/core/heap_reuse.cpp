#include "granpress/core/heap_reuse.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace granpress {

void reuse_freed_heap() {
#if defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
    // 32 MiB is glibc's own ceiling for its adaptive threshold on 64-bit systems.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

}  // namespace granpress
