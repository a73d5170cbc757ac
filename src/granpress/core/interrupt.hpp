#pragma once
// SIGINT / SIGTERM for long jobs: the handler only sets a flag; the job polls it at safe points,
// flushes what it has as partial results and throws Interrupted (exit 130, DESIGN 3).
namespace granpress {

void install_interrupt_handlers();
bool interrupt_requested();
// For tests: request or clear an interruption without a signal.
void request_interrupt();
void clear_interrupt();

}  // namespace granpress
