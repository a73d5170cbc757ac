// libFuzzer target: the CSV reader and its numeric column access.
#include <cstdint>
#include <string>

#include "granpress/core/error.hpp"
#include "granpress/io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto csv = granpress::io::parse_csv(text, "fuzz.csv");
        for (const auto& name : csv.header) (void)csv.numbers(name);
    } catch (const granpress::InputError&) {
    }
    return 0;
}
