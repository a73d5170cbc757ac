#include "granpress/core/interrupt.hpp"

#include <atomic>
#include <unistd.h>

#include <csignal>

namespace granpress {
namespace {
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

// The first signal asks the job to stop at its next safe point; a second one (the job is stuck,
// or the user insists) ends the process at once, as the default action would.
void on_signal(int) {
    if (interrupted.exchange(true, std::memory_order_relaxed)) _exit(130);
}
}  // namespace

void install_interrupt_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}
bool interrupt_requested() { return interrupted.load(std::memory_order_relaxed); }
void request_interrupt() { interrupted.store(true); }
void clear_interrupt() { interrupted.store(false); }

}  // namespace granpress
