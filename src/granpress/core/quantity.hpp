#pragma once
// Physical quantities at the edges: "7.5 GPa", "350 um", "1560 kg/m3" -> SI doubles.
// Only cards and flags go through here; everything inside granpress is SI already.
#include <string>
#include <string_view>

namespace granpress {

// Exponents of length, mass and time: the only base dimensions granpress needs.
struct Dimension {
    int length = 0, mass = 0, time = 0;
    friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension speed{1, 0, -1};
inline constexpr Dimension pressure{-1, 1, -2};
inline constexpr Dimension density{-3, 1, 0};
inline constexpr Dimension force{1, 1, -2};
inline constexpr Dimension mass{0, 1, 0};
}  // namespace dim

// "pressure", "length", ... or the exponents, for messages.
std::string dimension_name(const Dimension& d);
// Example units for a dimension, for "expected a pressure such as "120 MPa"" messages.
std::string example_units(const Dimension& d);

struct Quantity {
    double value = 0.0;  // SI
    Dimension dimension;
};

// Parses "<number> [unit]"; a bare number is dimensionless. Throws InputError (without file
// context: the caller adds it) on malformed text or unknown units. Accepts products and quotients
// of known units with integer powers: "kg/m3", "kg/m^3", "g/cm3", "N/m", "m/s", "mm/s".
Quantity parse_quantity(std::string_view text);

// Parses and checks the dimension; a bare number is taken as SI in the expected dimension.
double parse_quantity_as(std::string_view text, const Dimension& expected);

}  // namespace granpress
