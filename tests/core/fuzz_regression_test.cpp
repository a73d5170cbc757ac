// Inputs the fuzzers (tests/fuzz) once broke: each must now end in an InputError, and every
// stored regression input must still be handled by the readers it was found for.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "granpress/core/error.hpp"
#include "granpress/core/quantity.hpp"

using namespace granpress;

TEST_CASE("Unit powers that overflow an int are rejected, not undefined behaviour", "[core][fuzz]") {
    REQUIRE_THROWS_AS(parse_quantity("0bar2000000100"), InputError);
    REQUIRE_THROWS_AS(parse_quantity("1 m^10"), InputError);
    REQUIRE(parse_quantity("1 m^-3").dimension == Dimension{-3, 0, 0});
}

TEST_CASE("Stored quantity regressions end in a value or an InputError", "[core][fuzz]") {
    for (const auto& entry : std::filesystem::directory_iterator("tests/fuzz/regressions")) {
        if (entry.path().filename().string().rfind("quantity-", 0) != 0) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        try {
            (void)parse_quantity(text.str());
        } catch (const InputError&) {
        }
    }
}
