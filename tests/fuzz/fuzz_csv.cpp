// libFuzzer target: the CSV reader, its numeric column access, and every reader built on it
// (packings for `dem --packing`, neighbour-shell tables for `--closure-file` and the cards).
// Each input ends in data or an InputError, never a crash, a hang or another exception.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "granpress/core/error.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/packing.hpp"

namespace {
// The path-based readers see the input as a file, as a user's would be.
const std::string& scratch_file() {
    static const std::string path = "/tmp/granpress-fuzz-" + std::to_string(::getpid()) + ".csv";
    return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto csv = granpress::io::parse_csv(text, "fuzz.csv");
        for (const auto& name : csv.header) (void)csv.numbers(name);
    } catch (const granpress::InputError&) {
    }
    std::ofstream(scratch_file(), std::ios::binary | std::ios::trunc) << text;
    try {
        (void)granpress::io::read_packing_csv(scratch_file());
    } catch (const granpress::InputError&) {
    }
    try {
        granpress::medium::ClosureSettings closure;
        granpress::io::read_neighbour_table(scratch_file(), closure);
    } catch (const granpress::InputError&) {
    }
    return 0;
}
