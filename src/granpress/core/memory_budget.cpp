#include "granpress/core/memory_budget.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress {
namespace {
std::atomic<std::size_t> budget_bytes{0};
constexpr double gib = 1024.0 * 1024.0 * 1024.0;
}  // namespace

void set_memory_budget(std::size_t bytes) { budget_bytes = bytes; }
std::size_t memory_budget() { return budget_bytes; }

std::size_t available_memory_bytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string line;
    while (std::getline(meminfo, line)) {
        std::istringstream fields(line);
        std::string key;
        std::size_t kib = 0;
        if (fields >> key >> kib && key == "MemAvailable:") return kib * 1024;
    }
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
}

void require_memory(double estimate_bytes, const std::string& what, const std::string& advice) {
    const std::size_t budget = memory_budget();
    if (budget == 0 || estimate_bytes <= static_cast<double>(budget)) return;
    throw InputError(fmt::format("{} needs about {:.3g} GiB of memory, more than the {:.3g} GiB available; {}", what,
                                 estimate_bytes / gib, static_cast<double>(budget) / gib, advice));
}

}  // namespace granpress
