#include "granpress/core/quantity.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "granpress/core/error.hpp"

namespace granpress {
namespace {

struct Unit {
    std::string_view symbol;
    double scale;  // SI value of one unit
    Dimension dimension;
};

// Base units with their SI factor; prefixed forms are listed explicitly so that an unknown
// symbol is an error rather than a guess ("Mpa" is not "MPa").
constexpr std::array units{
    Unit{"m", 1.0, dim::length},        Unit{"cm", 1e-2, dim::length},
    Unit{"mm", 1e-3, dim::length},      Unit{"um", 1e-6, dim::length},
    Unit{"\xC2\xB5m", 1e-6, dim::length}, Unit{"nm", 1e-9, dim::length},
    Unit{"kg", 1.0, dim::mass},         Unit{"g", 1e-3, dim::mass},
    Unit{"mg", 1e-6, dim::mass},        Unit{"s", 1.0, dim::time},
    Unit{"ms", 1e-3, dim::time},        Unit{"us", 1e-6, dim::time},
    Unit{"min", 60.0, dim::time},       Unit{"Pa", 1.0, dim::pressure},
    Unit{"kPa", 1e3, dim::pressure},    Unit{"MPa", 1e6, dim::pressure},
    Unit{"GPa", 1e9, dim::pressure},    Unit{"bar", 1e5, dim::pressure},
    Unit{"N", 1.0, dim::force},         Unit{"mN", 1e-3, dim::force},
    Unit{"kN", 1e3, dim::force},        Unit{"uN", 1e-6, dim::force},
};

[[noreturn]] void fail(std::string_view text, const std::string& why) {
    throw InputError("cannot read quantity \"" + std::string(text) + "\": " + why);
}

Dimension scaled(const Dimension& d, int power) {
    return {d.length * power, d.mass * power, d.time * power};
}
Dimension combined(const Dimension& a, const Dimension& b) {
    return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

// One factor: symbol followed by an optional integer power ("m3", "m^3", "s^-1").
void apply_factor(std::string_view whole, std::string_view factor, int sign, Quantity& q) {
    std::size_t end = 0;
    while (end < factor.size() && (std::isalpha(static_cast<unsigned char>(factor[end])) ||
                                   static_cast<unsigned char>(factor[end]) >= 0x80))
        ++end;
    const std::string_view symbol = factor.substr(0, end);
    std::string_view power_text = factor.substr(end);
    if (!power_text.empty() && power_text.front() == '^') power_text.remove_prefix(1);
    int power = 1;
    if (!power_text.empty()) {
        auto [ptr, ec] = std::from_chars(power_text.data(), power_text.data() + power_text.size(), power);
        if (ec != std::errc() || ptr != power_text.data() + power_text.size() || power == 0 || power < -4 ||
            power > 4)
            fail(whole, "bad power in unit \"" + std::string(factor) + "\" (an integer from -4 to 4)");
    }
    for (const Unit& u : units) {
        if (u.symbol == symbol) {
            q.value *= std::pow(u.scale, sign * power);
            q.dimension = combined(q.dimension, scaled(u.dimension, sign * power));
            return;
        }
    }
    fail(whole, "unknown unit \"" + std::string(symbol) +
                    "\" (known: m cm mm um nm kg g mg s ms us min Pa kPa MPa GPa bar N mN kN uN)");
}

}  // namespace

std::string dimension_name(const Dimension& d) {
    if (d == dim::none) return "dimensionless number";
    if (d == dim::length) return "length";
    if (d == dim::time) return "time";
    if (d == dim::speed) return "speed";
    if (d == dim::pressure) return "pressure";
    if (d == dim::density) return "density";
    if (d == dim::force) return "force";
    if (d == dim::mass) return "mass";
    return "quantity of dimension L^" + std::to_string(d.length) + " M^" + std::to_string(d.mass) +
           " T^" + std::to_string(d.time);
}

std::string example_units(const Dimension& d) {
    if (d == dim::length) return "\"350 um\", \"10 mm\"";
    if (d == dim::time) return "\"2 ms\"";
    if (d == dim::speed) return "\"10 mm/s\"";
    if (d == dim::pressure) return "\"120 MPa\", \"7.5 GPa\"";
    if (d == dim::density) return "\"1560 kg/m3\"";
    if (d == dim::force) return "\"2 N\"";
    if (d == dim::mass) return "\"3 mg\"";
    return "a plain number";
}

Quantity parse_quantity(std::string_view text) {
    std::size_t begin = 0;
    while (begin < text.size() && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
    std::string_view rest = text.substr(begin);
    if (rest.empty()) fail(text, "empty");
    if (rest.front() == '+') rest.remove_prefix(1);  // from_chars does not take a leading '+'
    Quantity q;
    auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), q.value);
    if (ec == std::errc::result_out_of_range) fail(text, "number out of range");
    if (ec != std::errc()) fail(text, "expected a number first, such as \"120 MPa\"");
    if (!std::isfinite(q.value)) fail(text, "not a finite number");
    std::string_view unit = rest.substr(static_cast<std::size_t>(ptr - rest.data()));
    while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) unit.remove_prefix(1);
    while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.back()))) unit.remove_suffix(1);
    int sign = 1;
    while (!unit.empty()) {
        std::size_t cut = unit.find_first_of("/* ");
        std::string_view factor = unit.substr(0, cut);
        if (factor.empty()) fail(text, "malformed unit");
        apply_factor(text, factor, sign, q);
        if (cut == std::string_view::npos) break;
        const char op = unit[cut];
        unit.remove_prefix(cut + 1);
        if (op == '/') {
            if (sign == -1) fail(text, "only one '/' allowed in a unit");
            sign = -1;
        }
        if (unit.empty()) fail(text, "unit ends with an operator");
    }
    if (!std::isfinite(q.value)) fail(text, "not a finite number after unit conversion");
    return q;
}

double parse_quantity_as(std::string_view text, const Dimension& expected) {
    Quantity q = parse_quantity(text);
    const bool bare_number = q.dimension == dim::none;
    if (!bare_number && !(q.dimension == expected))
        fail(text, "this is a " + dimension_name(q.dimension) + ", expected a " +
                       dimension_name(expected) + " such as " + example_units(expected));
    return q.value;
}

}  // namespace granpress
