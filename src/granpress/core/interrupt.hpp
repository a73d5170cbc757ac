#pragma once
// SIGINT / SIGTERM for long jobs: the handler only sets a flag; the job polls it at safe points,
// flushes what it has as partial results and throws Interrupted (exit 130, DESIGN 3). Only the
// jobs that poll install the handlers (dem, compare's DEM, screen): every other command keeps the
// default action, so a signal always ends it (its files are written atomically, never half).
// A second signal ends a polling job at once.
namespace granpress {

void install_interrupt_handlers();
bool interrupt_requested();
// For tests: request or clear an interruption without a signal.
void request_interrupt();
void clear_interrupt();

}  // namespace granpress
