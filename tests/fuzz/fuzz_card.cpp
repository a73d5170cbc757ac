// libFuzzer target: any text read as a material card and as a scenario card ends in a validated
// object or an InputError, never a crash, a hang or another exception.
#include <cstdint>
#include <string>

#include "granpress/core/error.hpp"
#include "granpress/io/material_card.hpp"
#include "granpress/io/scenario_card.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)granpress::io::read_material_card(granpress::io::parse_card(text, "fuzz.toml"));
    } catch (const granpress::InputError&) {
    }
    try {
        (void)granpress::io::read_scenario_card(granpress::io::parse_card(text, "fuzz.toml"));
    } catch (const granpress::InputError&) {
    }
    return 0;
}
