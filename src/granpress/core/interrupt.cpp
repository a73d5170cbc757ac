#include "granpress/core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace granpress {
namespace {
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

void on_signal(int) { interrupted.store(true, std::memory_order_relaxed); }
}  // namespace

void install_interrupt_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}
bool interrupt_requested() { return interrupted.load(std::memory_order_relaxed); }
void request_interrupt() { interrupted.store(true); }
void clear_interrupt() { interrupted.store(false); }

}  // namespace granpress
