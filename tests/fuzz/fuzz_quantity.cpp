// libFuzzer target: the quantity parser must either return a finite value or throw InputError.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "granpress/core/error.hpp"
#include "granpress/core/quantity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto q = granpress::parse_quantity(text);
        if (!std::isfinite(q.value)) std::abort();  // a silently wrong number
        (void)granpress::parse_quantity_as(text, granpress::dim::pressure);
    } catch (const granpress::InputError&) {
    }
    return 0;
}
