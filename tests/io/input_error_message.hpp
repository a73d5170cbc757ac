#pragma once
// Runs `f` and returns its InputError message; fails the test when nothing is thrown.
#include <catch2/catch.hpp>

#include <string>

#include "granpress/core/error.hpp"

namespace granpress::test {
template <class F>
std::string input_error_message(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no InputError thrown");
    return "";
}
}  // namespace granpress::test
