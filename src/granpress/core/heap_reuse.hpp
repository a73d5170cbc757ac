#pragma once
// The DEM engine rebuilds its contact store and neighbour lists every few dozen steps: a few
// megabytes freed and allocated again each time. With glibc's defaults the freed blocks go back
// to the kernel (munmap, or a trim of the heap top) and every page of the new ones faults in
// again: 130 thousand minor faults in one bench_dem run. Set once by a program (cli/main.cpp,
// bench/), never by a kernel.
namespace granpress {

// Keeps freed memory in the process for reuse: blocks under 32 MiB come from the heap, and the
// heap is trimmed only when 512 MiB lie free at its top. No effect where the C library has no
// such settings.
void reuse_freed_heap();

}  // namespace granpress
