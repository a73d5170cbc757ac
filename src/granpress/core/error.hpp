#pragma once
// Errors with context. Every failure the user can cause or the numerics can hit ends in one of
// these, and cli/main.cpp turns it into a message and an exit code (DESIGN 3).
#include <stdexcept>
#include <string>

namespace granpress {

enum ExitCode : int { exit_ok = 0, exit_bad_input = 2, exit_numerical = 3, exit_interrupted = 130 };

// Bad input: a card, a flag, a data file. `where` is "file:line" or a flag name.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// The numerics failed: diverged, unstable, NaN. The message says where and what to change.
class NumericalError : public std::runtime_error {
public:
    explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

// Ctrl-C / SIGTERM seen by a long job; results so far are already flushed as partial.
class Interrupted : public std::runtime_error {
public:
    explicit Interrupted(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace granpress
