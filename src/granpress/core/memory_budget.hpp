#pragma once
// Requests that cannot fit in memory are refused before anything is allocated, with the estimate
// (issue 7): a DEM bed of 10^8 granules or a medium of 10^9 cohorts would otherwise end in a
// bad_alloc after minutes, or in the kernel's OOM killer with no message at all. The budget is
// set once by the program (cli/main.cpp, from the machine's available memory); the kernels only
// compare numbers against it, so they stay free of I/O.
#include <cstddef>
#include <string>

namespace granpress {

// Bytes a single request may use; 0 (the default, e.g. in tests) means no limit.
void set_memory_budget(std::size_t bytes);
std::size_t memory_budget();
// MemAvailable of /proc/meminfo (physical memory if that cannot be read), bytes.
std::size_t available_memory_bytes();
// Throws InputError if `estimate_bytes` exceeds the budget, naming `what` needs it, the estimate,
// the budget and `advice` (what to reduce).
void require_memory(double estimate_bytes, const std::string& what, const std::string& advice);

}  // namespace granpress
