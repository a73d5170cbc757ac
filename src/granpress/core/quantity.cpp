#include "granpress/core/quantity.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "granpress/core/error.hpp"

namespace granpress {
namespace {

// One unit: SI value = factor · 10^decimal_exponent. Keeping the power of ten apart lets the
// parser apply it to the decimal text itself, so "200 um" is the double nearest to 2e-4 (a
// multiplication by 1e-6 would be off by one ulp).
struct Unit {
    std::string_view symbol;
    int decimal_exponent;
    double factor;
    Dimension dimension;
};

// Prefixed forms are listed explicitly so that an unknown symbol is an error rather than a
// guess ("Mpa" is not "MPa"). The micro prefix is accepted as "u", as the micro sign U+00B5 and
// as the Greek mu U+03BC: the two look alike and keyboards produce either.
constexpr std::array units{
    Unit{"m", 0, 1.0, dim::length},          Unit{"cm", -2, 1.0, dim::length},
    Unit{"mm", -3, 1.0, dim::length},        Unit{"um", -6, 1.0, dim::length},
    Unit{"\xC2\xB5m", -6, 1.0, dim::length}, Unit{"\xCE\xBCm", -6, 1.0, dim::length},
    Unit{"nm", -9, 1.0, dim::length},
    Unit{"kg", 0, 1.0, dim::mass},           Unit{"g", -3, 1.0, dim::mass},
    Unit{"mg", -6, 1.0, dim::mass},          Unit{"s", 0, 1.0, dim::time},
    Unit{"ms", -3, 1.0, dim::time},          Unit{"us", -6, 1.0, dim::time},
    Unit{"\xC2\xB5s", -6, 1.0, dim::time},   Unit{"\xCE\xBCs", -6, 1.0, dim::time},
    Unit{"min", 0, 60.0, dim::time},         Unit{"Pa", 0, 1.0, dim::pressure},
    Unit{"kPa", 3, 1.0, dim::pressure},      Unit{"MPa", 6, 1.0, dim::pressure},
    Unit{"GPa", 9, 1.0, dim::pressure},      Unit{"bar", 5, 1.0, dim::pressure},
    Unit{"N", 0, 1.0, dim::force},           Unit{"mN", -3, 1.0, dim::force},
    Unit{"kN", 3, 1.0, dim::force},          Unit{"uN", -6, 1.0, dim::force},
    Unit{"\xC2\xB5N", -6, 1.0, dim::force},  Unit{"\xCE\xBCN", -6, 1.0, dim::force},
};

// The unit part of a quantity, accumulated factor by factor.
struct Scale {
    int decimal_exponent = 0;
    double factor = 1.0;
    Dimension dimension;
};

bool same_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

// The text is echoed with line breaks escaped, so that the message stays one line.
[[noreturn]] void fail(std::string_view text, const std::string& why) {
    std::string shown;
    for (char c : text) shown += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
    throw InputError("cannot read quantity \"" + shown + "\": " + why);
}

Dimension scaled(const Dimension& d, int power) {
    return {d.length * power, d.mass * power, d.time * power};
}
Dimension combined(const Dimension& a, const Dimension& b) {
    return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

// One factor: symbol followed by an optional integer power ("m3", "m^3", "s^-1").
void apply_factor(std::string_view whole, std::string_view factor, int sign, Scale& scale) {
    std::size_t end = 0;
    while (end < factor.size() && (std::isalpha(static_cast<unsigned char>(factor[end])) ||
                                   static_cast<unsigned char>(factor[end]) >= 0x80))
        ++end;
    const std::string_view symbol = factor.substr(0, end);
    if (symbol.empty()) fail(whole, "malformed unit \"" + std::string(factor) + "\" (expected a unit symbol)");
    std::string_view power_text = factor.substr(end);
    const bool caret = !power_text.empty() && power_text.front() == '^';
    if (caret) power_text.remove_prefix(1);
    if (caret && power_text.empty()) fail(whole, "missing power after '^' in unit \"" + std::string(factor) + "\"");
    int power = 1;
    if (!power_text.empty()) {
        auto [ptr, ec] = std::from_chars(power_text.data(), power_text.data() + power_text.size(), power);
        if (ec != std::errc() || ptr != power_text.data() + power_text.size() || power == 0 || power < -9 || power > 9)
            fail(whole, "bad power in unit \"" + std::string(factor) + "\" (an integer from -9 to 9, not 0)");
    }
    for (const Unit& u : units) {
        if (u.symbol == symbol) {
            scale.decimal_exponent += u.decimal_exponent * sign * power;
            scale.factor *= std::pow(u.factor, sign * power);
            scale.dimension = combined(scale.dimension, scaled(u.dimension, sign * power));
            return;
        }
    }
    std::string hint;
    for (const Unit& u : units)
        if (same_ignoring_case(u.symbol, symbol)) hint = " (did you mean \"" + std::string(u.symbol) + "\"?)";
    fail(whole, "unknown unit \"" + std::string(symbol) + "\"" + hint +
                    "; known: m cm mm um nm kg g mg s ms us min Pa kPa MPa GPa bar N mN kN uN (micro also as \xC2\xB5)");
}

// The decimal number `number` times 10^shift, correctly rounded: the shift goes into the
// exponent of the text, which is parsed once more.
double shifted(std::string_view whole, std::string_view number, int shift) {
    std::string_view mantissa = number;
    long exponent = 0;
    if (const std::size_t e = number.find_first_of("eE"); e != std::string_view::npos) {
        mantissa = number.substr(0, e);
        std::string_view digits = number.substr(e + 1);
        if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
        auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
        if (ec != std::errc() || ptr != digits.data() + digits.size()) fail(whole, "number out of range");
    }
    const std::string text = std::string(mantissa) + "e" + std::to_string(exponent + shift);
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) fail(whole, "number out of range after unit conversion");
    if (ec != std::errc() || ptr != text.data() + text.size()) fail(whole, "malformed number");
    return value;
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

namespace {
// parse_quantity, also saying whether the text had a unit at all ("5 mm/m" has one that cancels).
Quantity parse(std::string_view text, bool& has_unit) {
    std::size_t begin = 0;
    while (begin < text.size() && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
    std::string_view rest = text.substr(begin);
    if (rest.empty()) fail(text, "empty");
    if (rest.front() == '+') {  // from_chars does not take a leading '+'
        rest.remove_prefix(1);
        if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) fail(text, "two signs before the number");
    }
    Quantity q;
    auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), q.value);
    if (ec == std::errc::result_out_of_range) fail(text, "number out of range");
    if (ec != std::errc()) fail(text, "expected a number first, such as \"120 MPa\"");
    if (!std::isfinite(q.value)) fail(text, "not a finite number");
    const std::string_view number = rest.substr(0, static_cast<std::size_t>(ptr - rest.data()));
    std::string_view unit = rest.substr(number.size());
    while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) unit.remove_prefix(1);
    while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.back()))) unit.remove_suffix(1);
    // Factors are separated by '*', '/' or spaces (a product); spaces around '*' and '/' are
    // allowed ("kg / m3").
    auto skip_spaces = [](std::string_view& v) {
        while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    };
    has_unit = !unit.empty();
    Scale scale;
    int sign = 1;
    while (!unit.empty()) {
        std::size_t cut = unit.find_first_of("/* \t");
        std::string_view factor = unit.substr(0, cut);
        if (factor.empty()) fail(text, "malformed unit");
        apply_factor(text, factor, sign, scale);
        if (cut == std::string_view::npos) break;
        char op = unit[cut];
        unit.remove_prefix(cut + 1);
        skip_spaces(unit);
        if (std::isspace(static_cast<unsigned char>(op)) && !unit.empty() && (unit.front() == '/' || unit.front() == '*')) {
            op = unit.front();
            unit.remove_prefix(1);
            skip_spaces(unit);
        }
        if (op == '/') {
            if (sign == -1) fail(text, "only one '/' allowed in a unit");
            sign = -1;
        }
        if (unit.empty()) fail(text, "unit ends with an operator");
    }
    q.dimension = scale.dimension;
    if (scale.decimal_exponent != 0 && q.value != 0.0) q.value = shifted(text, number, scale.decimal_exponent);
    q.value *= scale.factor;
    if (!std::isfinite(q.value)) fail(text, "number out of range after unit conversion");
    return q;
}
}  // namespace

Quantity parse_quantity(std::string_view text) {
    bool has_unit = false;
    return parse(text, has_unit);
}

double parse_quantity_as(std::string_view text, const Dimension& expected) {
    bool has_unit = false;
    Quantity q = parse(text, has_unit);
    const bool bare_number = !has_unit;  // taken as SI in the expected dimension
    if (!bare_number && !(q.dimension == expected))
        fail(text, "this is a " + dimension_name(q.dimension) + ", expected a " +
                       dimension_name(expected) + " such as " + example_units(expected));
    return q.value;
}

}  // namespace granpress
