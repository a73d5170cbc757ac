// The quantity parser at the edge (core/quantity): SI numbers, prefixed and compound units,
// dimension checks, and every malformed input a card or flag can hold.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "granpress/core/error.hpp"
#include "granpress/core/quantity.hpp"

using granpress::Dimension;
using granpress::InputError;
using granpress::parse_quantity;
using granpress::parse_quantity_as;
namespace dim = granpress::dim;

namespace {
// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string error_of(const std::string& text, const Dimension* expected = nullptr) {
    try {
        if (expected)
            parse_quantity_as(text, *expected);
        else
            parse_quantity(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("bare numbers are SI and dimensionless", "[quantity]") {
    CHECK(parse_quantity("0.3").value == 0.3);
    CHECK(parse_quantity("0.3").dimension == dim::none);
    CHECK(parse_quantity("-0.25").value == -0.25);
    CHECK(parse_quantity("+2").value == 2.0);
    CHECK(parse_quantity("1e9").value == 1e9);
    CHECK(parse_quantity("1.5E-3").value == 1.5e-3);
    CHECK(parse_quantity("7").value == 7.0);
    // A bare number read as a dimensioned quantity is taken as SI.
    CHECK(parse_quantity_as("7.5e9", dim::pressure) == 7.5e9);
    CHECK(parse_quantity_as("0.00035", dim::length) == 0.00035);
}

TEST_CASE("prefixed units convert to the double nearest the decimal SI value", "[quantity]") {
    // Exact equality on purpose: "200 um" must be the same double as the literal 200e-6.
    struct Case {
        const char* text;
        double si;
        Dimension dimension;
    };
    const Case cases[] = {
        {"350 um", 350e-6, dim::length},   {"200 um", 200e-6, dim::length},  {"710 um", 710e-6, dim::length},
        {"90 um", 90e-6, dim::length},     {"400 um", 400e-6, dim::length},  {"10 mm", 10e-3, dim::length},
        {"0.1 mm", 0.1e-3, dim::length},   {"2.5 cm", 2.5e-2, dim::length},  {"40 nm", 40e-9, dim::length},
        {"3 m", 3.0, dim::length},         {"7.5 GPa", 7.5e9, dim::pressure}, {"120 MPa", 120e6, dim::pressure},
        {"3.7 GPa", 3.7e9, dim::pressure}, {"250 kPa", 250e3, dim::pressure}, {"2 bar", 2e5, dim::pressure},
        {"101325 Pa", 101325.0, dim::pressure}, {"2 ms", 2e-3, dim::time},  {"5 us", 5e-6, dim::time},
        {"1.5 s", 1.5, dim::time},         {"2 min", 120.0, dim::time},      {"3 mg", 3e-6, dim::mass},
        {"4 g", 4e-3, dim::mass},          {"1.2 kg", 1.2, dim::mass},       {"2 N", 2.0, dim::force},
        {"3 mN", 3e-3, dim::force},        {"1.5 kN", 1.5e3, dim::force},    {"7 uN", 7e-6, dim::force},
        {"1.5e3 MPa", 1.5e9, dim::pressure}, {"2e-1 mm", 2e-4, dim::length}, {"-3 GPa", -3e9, dim::pressure},
        {"1e+2 MPa", 1e8, dim::pressure},  {"1E3 um", 1e-3, dim::length},    {".5 GPa", 0.5e9, dim::pressure},
        {"5. MPa", 5e6, dim::pressure},    {"+7.5 GPa", 7.5e9, dim::pressure}, {"0.0035e-1 m", 3.5e-4, dim::length},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const auto q = parse_quantity(c.text);
        CHECK(q.value == c.si);
        CHECK(q.dimension == c.dimension);
    }
}

TEST_CASE("compound units: densities, speeds, stiffnesses", "[quantity]") {
    struct Case {
        const char* text;
        double si;
        Dimension dimension;
    };
    const Dimension stiffness{0, 1, -2};  // N/m
    const Case cases[] = {
        {"1560 kg/m3", 1560.0, dim::density},  {"1560 kg/m^3", 1560.0, dim::density},
        {"1.56 g/cm3", 1560.0, dim::density},  {"2.31 g/cm^3", 2310.0, dim::density},
        {"1 g/cm3", 1000.0, dim::density},     {"1540 kg m^-3", 1540.0, dim::density},
        {"1540 kg*m^-3", 1540.0, dim::density}, {"2 m/s", 2.0, dim::speed},
        {"10 mm/s", 10e-3, dim::speed},        {"0.5 mm/s", 0.5e-3, dim::speed},
        {"3 m s^-1", 3.0, dim::speed},         {"6 mm/min", 1e-4, dim::speed},
        {"5e5 N/m", 5e5, stiffness},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const auto q = parse_quantity(c.text);
        CHECK(q.value == Approx(c.si).epsilon(1e-15));
        CHECK(q.dimension == c.dimension);
    }
    // Powers of ten are applied exactly, so these are bit-for-bit the decimal values.
    CHECK(parse_quantity("1 g/cm3").value == 1000.0);
    CHECK(parse_quantity("2.31 g/cm3").value == 2310.0);
    CHECK(parse_quantity("10 mm/s").value == 0.01);
}

TEST_CASE("micro in UTF-8: the micro sign and the Greek mu", "[quantity]") {
    CHECK(parse_quantity("350 \xC2\xB5m").value == 350e-6);  // U+00B5 MICRO SIGN
    CHECK(parse_quantity("350 \xCE\xBCm").value == 350e-6);  // U+03BC GREEK SMALL LETTER MU
    CHECK(parse_quantity("350 \xC2\xB5m").dimension == dim::length);
    CHECK(parse_quantity("5 \xC2\xB5s").value == 5e-6);
    CHECK(parse_quantity("5 \xC2\xB5s").dimension == dim::time);
    CHECK(parse_quantity("8 \xCE\xBCN").value == 8e-6);
    // Another non-ASCII symbol is an unknown unit, not a crash.
    CHECK_THAT(error_of("3 \xC3\x85"), Catch::Contains("unknown unit"));
}

TEST_CASE("whitespace around the number and in the unit", "[quantity]") {
    CHECK(parse_quantity("120MPa").value == 120e6);
    CHECK(parse_quantity("  120 MPa  ").value == 120e6);
    CHECK(parse_quantity("\t120\tMPa\n").value == 120e6);
    CHECK(parse_quantity("1560   kg/m3").value == 1560.0);
    CHECK(parse_quantity("1560 kg / m3").value == 1560.0);
    CHECK(parse_quantity("1560 kg /m3").value == 1560.0);
    CHECK(parse_quantity("1560 kg/ m3").dimension == dim::density);
    CHECK(parse_quantity("1540 kg * m^-3").dimension == dim::density);
    CHECK(parse_quantity(" 0.3 ").value == 0.3);
}

TEST_CASE("unknown units are refused and named", "[quantity]") {
    const std::string gpa = error_of("7.5 Gpa");
    CHECK_THAT(gpa, Catch::Contains("7.5 Gpa") && Catch::Contains("unknown unit \"Gpa\"") &&
                        Catch::Contains("did you mean \"GPa\"") && Catch::Contains("known: m cm mm um"));
    CHECK_THAT(error_of("120 Mpa"), Catch::Contains("did you mean \"MPa\""));
    CHECK_THAT(error_of("3 psi"), Catch::Contains("unknown unit \"psi\""));
    CHECK_THAT(error_of("3 psi"), !Catch::Contains("did you mean"));
    CHECK_THAT(error_of("1560 kg/l"), Catch::Contains("unknown unit \"l\""));
    CHECK_THAT(error_of("5 inch"), Catch::Contains("unknown unit"));
}

TEST_CASE("a unit of the wrong dimension is refused with the expected dimension", "[quantity]") {
    const std::string msg = error_of("5 mm", &dim::pressure);
    CHECK_THAT(msg, Catch::Contains("\"5 mm\"") && Catch::Contains("this is a length") &&
                        Catch::Contains("expected a pressure") && Catch::Contains("120 MPa"));
    CHECK_THAT(error_of("120 MPa", &dim::length), Catch::Contains("this is a pressure, expected a length"));
    CHECK_THAT(error_of("1560 kg/m2", &dim::density), Catch::Contains("L^-2 M^1 T^0"));
    CHECK_THAT(error_of("10 mm/s", &dim::length), Catch::Contains("this is a speed"));
    CHECK_THAT(error_of("0.3 MPa", &dim::none), Catch::Contains("expected a dimensionless number"));
    // Units that cancel are still units: not a bare SI number in the expected dimension.
    CHECK_THAT(error_of("5 mm/m", &dim::pressure), Catch::Contains("this is a dimensionless number, expected a pressure"));
    CHECK(parse_quantity_as("5 mm/m", dim::none) == Approx(5e-3).epsilon(1e-15));
    CHECK(parse_quantity_as("350 um", dim::length) == 350e-6);
    CHECK(parse_quantity_as("1560 kg/m3", dim::density) == 1560.0);
}

TEST_CASE("malformed quantities are refused with a reason", "[quantity]") {
    CHECK_THAT(error_of(""), Catch::Contains("empty"));
    CHECK_THAT(error_of("   "), Catch::Contains("empty"));
    CHECK_THAT(error_of("MPa"), Catch::Contains("expected a number first"));
    CHECK_THAT(error_of("abc"), Catch::Contains("expected a number first"));
    CHECK_THAT(error_of(". MPa"), Catch::Contains("expected a number first"));
    CHECK_THAT(error_of("0x10 Pa"), Catch::StartsWith("cannot read quantity \"0x10 Pa\""));  // no hexadecimal
    CHECK_THAT(error_of("1.5.3 MPa"), Catch::Contains("malformed unit"));
    CHECK_THAT(error_of("1,5 MPa"), Catch::Contains("malformed unit"));
    CHECK_THAT(error_of("5 3"), Catch::Contains("malformed unit"));
    CHECK_THAT(error_of("+-5"), Catch::Contains("two signs"));
    CHECK_THAT(error_of("1560 kg/"), Catch::Contains("ends with an operator"));
    CHECK_THAT(error_of("1560 kg/m3/s"), Catch::Contains("only one '/'"));
    CHECK_THAT(error_of("1560 kg//m3"), Catch::Contains("malformed unit"));
    CHECK_THAT(error_of("1560 /m3"), Catch::Contains("malformed unit"));
    CHECK_THAT(error_of("1560 kg/m^"), Catch::Contains("missing power after '^'"));
    CHECK_THAT(error_of("1560 kg/m^x"), Catch::Contains("bad power"));
    CHECK_THAT(error_of("1560 kg/m0"), Catch::Contains("bad power"));
    CHECK_THAT(error_of("1560 kg/m3.5"), Catch::Contains("bad power"));
    CHECK_THAT(error_of("1 mm^999999999"), Catch::Contains("bad power"));  // no integer overflow
    CHECK_THAT(error_of("1 m^10"), Catch::Contains("from -9 to 9"));
    CHECK(parse_quantity("1 m^-9").dimension == Dimension{-9, 0, 0});
    CHECK(error_of("5\nGpa") == "cannot read quantity \"5\\nGpa\": unknown unit \"Gpa\" (did you mean \"GPa\"?); known: "
                                 "m cm mm um nm kg g mg s ms us min Pa kPa MPa GPa bar N mN kN uN (micro also as \xC2\xB5)");
    // Every message quotes the text it could not read.
    CHECK_THAT(error_of("1560 kg/m3/s"), Catch::StartsWith("cannot read quantity \"1560 kg/m3/s\""));
}

TEST_CASE("NaN, infinity and overflow are refused", "[quantity]") {
    for (const char* text : {"nan", "NaN", "-nan", "nan MPa", "inf", "-inf", "infinity GPa", "+inf"}) {
        INFO(text);
        CHECK_THAT(error_of(text), Catch::Contains("not a finite number"));
    }
    CHECK_THAT(error_of("1e400"), Catch::Contains("out of range"));
    CHECK_THAT(error_of("1e400 Pa"), Catch::Contains("out of range"));
    // Finite as written, infinite once converted to SI.
    CHECK_THAT(error_of("1e305 GPa"), Catch::Contains("out of range after unit conversion"));
    CHECK_THAT(error_of("1e-320 nm"), Catch::Contains("out of range"));
    // The largest values that still fit are kept.
    CHECK(parse_quantity("1e299 GPa").value == 1e308);
    CHECK(parse_quantity("0 GPa").value == 0.0);
}

TEST_CASE("dimension names and examples used in messages", "[quantity]") {
    CHECK(granpress::dimension_name(dim::pressure) == "pressure");
    CHECK(granpress::dimension_name(dim::density) == "density");
    CHECK(granpress::dimension_name(dim::none) == "dimensionless number");
    CHECK(granpress::dimension_name(Dimension{2, 0, 0}) == "quantity of dimension L^2 M^0 T^0");
    CHECK_THAT(granpress::example_units(dim::density), Catch::Contains("kg/m3"));
    CHECK(granpress::example_units(dim::none) == "a plain number");
}

TEST_CASE("random text never escapes as anything but InputError", "[quantity]") {
    // Seeded: the same strings every run. Mixes the characters the grammar cares about.
    std::mt19937 rng(20261212);
    const std::string alphabet = "0123456789.eE+-/*^ \tmkgsuNPaMGbrin\xC2\xB5\xCE\xBC,x";
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1), length(0, 14);
    int parsed = 0, refused = 0;
    for (int i = 0; i < 20000; ++i) {
        std::string text;
        for (std::size_t n = length(rng); n > 0; --n) text += alphabet[pick(rng)];
        try {
            const auto q = parse_quantity(text);
            INFO(text);
            CHECK(std::isfinite(q.value));
            ++parsed;
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::StartsWith("cannot read quantity \"" + text + "\": "));
            ++refused;
        }
    }
    CHECK(parsed > 100);  // the generator does produce valid quantities, so both paths ran
    CHECK(refused > 100);
}
