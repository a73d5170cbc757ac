// Material cards (io/material_card): the shipped cards load with exact SI values, and every bad
// input of issue 2 gets one message naming the file, the line, the key and the allowed range.
#include <catch2/catch.hpp>

#include "input_error_message.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/material_card.hpp"

using granpress::DeltaERule;
using granpress::InputError;
using granpress::Material;
using granpress::RollingModel;
using granpress::SizeShape;
using granpress::io::check_cap_against_yield;
using granpress::io::load_material_card;
using granpress::io::MaterialCard;
using granpress::io::parse_card;
using granpress::io::read_material_card;

namespace {

// A valid card; the line numbers below are part of the tests.
const std::string good_card = R"(name = "test granules"
young_modulus = "7.5 GPa"
poisson_ratio = 0.3
yield_pressure = "100 MPa"
true_density = "1560 kg/m3"
max_plastic_indentation_ratio = 0.22
sliding_friction = 0.5
rolling_friction = 0.05
wall_friction = 0.2

[size]
distribution = "monodisperse"
diameter = "400 um"

[provenance]
young_modulus = "assumed"
poisson_ratio = "assumed"
yield_pressure = "assumed"
true_density = "literature"
max_plastic_indentation_ratio = "assumed"
sliding_friction = "assumed"
rolling_friction = "assumed"
wall_friction = "assumed"
size = "assumed"
)";

// `good_card` with the first occurrence of `from` replaced by `to` (the test fails if absent).
std::string edited(const std::string& from, const std::string& to, std::string text = good_card) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

MaterialCard read(const std::string& text) { return read_material_card(parse_card(text, "t.toml")); }

std::string error_of(const std::string& text) {
    try {
        read(text);
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("card accepted: " << text);
    return "";
}

template <class F>
std::string error_of_call(F&& f) {
    return granpress::test::input_error_message(std::forward<F>(f));
}

std::string shipped(const std::string& name) {
    // Appended, not `std::string(…) + "…" + name`: GCC 12 warns falsely (-Warray-bounds) on that at -O1.
    std::string path = GRANPRESS_SOURCE_DIR "/models/materials/";
    path += name;
    return path;
}

// κe at which δe = δy for a per-particle flat-wall contact (and an equal-size pair):
// δy = (π Py (1−ν²) / (2E))² R, δe = κe R.
double wall_threshold(const Material& m) {
    const double r = std::numbers::pi * m.yield_pressure * (1.0 - m.poisson_ratio * m.poisson_ratio) /
                     (2.0 * m.young_modulus);
    return r * r;
}

}  // namespace

TEST_CASE("a valid card reads into exact SI values", "[material_card]") {
    const MaterialCard card = read(good_card);
    const Material& m = card.material;
    CHECK(card.path == "t.toml");
    CHECK(m.name == "test granules");
    CHECK(m.young_modulus == 7.5e9);
    CHECK(m.poisson_ratio == 0.3);
    CHECK(m.yield_pressure == 100e6);
    CHECK(m.true_density == 1560.0);
    CHECK(m.max_plastic_indentation_ratio == 0.22);
    CHECK(m.sliding_friction == 0.5);
    CHECK(m.rolling_friction == 0.05);
    CHECK(m.wall_friction == 0.2);
    CHECK(m.history_gap_ratio == 0.05);  // DESIGN 1.2 default
    CHECK(m.delta_e_rule == DeltaERule::per_particle);
    CHECK(m.rolling == RollingModel::spring_limited);
    CHECK(m.size.shape == SizeShape::monodisperse);
    CHECK(m.size.diameter == 400e-6);
    CHECK(card.provenance.size() == 9);
    CHECK(card.provenance.at("true_density") == "literature");

    // SI numbers work as well as strings with units, and give the same doubles.
    const Material si = read(edited("\"7.5 GPa\"", "7.5e9", edited("\"400 um\"", "4e-4"))).material;
    CHECK(si.young_modulus == m.young_modulus);
    CHECK(si.size.diameter == m.size.diameter);

    // The optional choices.
    const std::string options = edited("wall_friction = 0.2\n", "wall_friction = 0.2\ndelta_e_rule = \"effective-radius\"\n"
                                                                "rolling = \"constant-torque\"\nhistory_gap_ratio = 0.1\n",
                                       edited("size = \"assumed\"\n", "size = \"assumed\"\nhistory_gap_ratio = \"assumed\"\n"));
    const Material o = read(options).material;
    CHECK(o.delta_e_rule == DeltaERule::effective_radius);
    CHECK(o.rolling == RollingModel::constant_torque);
    CHECK(o.history_gap_ratio == 0.1);
}

TEST_CASE("κe from the intragranular porosity (pore exhaustion, DESIGN 1.3)", "[material_card]") {
    std::string text = edited("max_plastic_indentation_ratio = 0.22", "intragranular_porosity = 0.3");
    text = edited("max_plastic_indentation_ratio = \"assumed\"", "intragranular_porosity = \"assumed\"", text);
    CHECK(read(text).material.max_plastic_indentation_ratio == Approx(std::sqrt(4.0 * 0.3 / 24.0)).epsilon(1e-15));
    CHECK(read(text).material.max_plastic_indentation_ratio == Approx(0.2236).margin(1e-4));  // "≈ 0.22"

    std::string z = edited("intragranular_porosity = 0.3", "intragranular_porosity = 0.3\npore_exhaustion_coordination = 6", text);
    // A value set needs its provenance too.
    CHECK_THAT(error_of(z), Catch::StartsWith("t.toml:16: key 'provenance.pore_exhaustion_coordination': missing"));
    z = edited("size = \"assumed\"", "size = \"assumed\"\npore_exhaustion_coordination = \"assumed\"", z);
    CHECK(read(z).material.max_plastic_indentation_ratio == Approx(std::sqrt(4.0 * 0.3 / 18.0)).epsilon(1e-15));
    CHECK_THAT(error_of(edited("coordination = 6", "coordination = 30", z)),
               Catch::StartsWith("t.toml:7: key 'pore_exhaustion_coordination': value 30 is outside the allowed range [1, 20]"));
    CHECK_THAT(error_of(edited("intragranular_porosity = 0.3", "intragranular_porosity = 1", text)),
               Catch::StartsWith("t.toml:6: key 'intragranular_porosity': value 1 is outside the allowed range (0, 1)"));

    // Too small a porosity makes δe < δy: the message names the key that was given.
    const std::string tiny = edited("intragranular_porosity = 0.3", "intragranular_porosity = 1e-9", text);
    CHECK_THAT(error_of(tiny), Catch::StartsWith("t.toml:6: key 'intragranular_porosity': κe = ") &&
                                   Catch::Contains("κe must be at least"));
}

TEST_CASE("all shipped material cards load, contrast and carry provenance", "[material_card]") {
    std::set<std::string> names;
    std::set<SizeShape> shapes;
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(shipped(""))) {
        if (entry.path().extension() != ".toml") continue;
        INFO(entry.path().string());
        const MaterialCard card = load_material_card(entry.path().string());
        ++count;
        names.insert(card.material.name);
        shapes.insert(card.material.size.shape);
        for (const auto& [key, note] : card.provenance) CHECK_FALSE(note.empty());
        // Every card holds for a 10 mm die too, die-wall contacts included.
        CHECK_NOTHROW(check_cap_against_yield(card.material, card.path, 10e-3));
    }
    CHECK(count >= 4);
    CHECK(names.size() == static_cast<std::size_t>(count));
    CHECK(shapes.size() == 4);  // monodisperse, uniform-by-volume, log-normal, discrete

    const Material mcc = load_material_card(shipped("mcc-granules.toml")).material;
    const Material lactose = load_material_card(shipped("lactose-granules.toml")).material;
    const Material starch = load_material_card(shipped("starch-granules.toml")).material;
    const Material dcp = load_material_card(shipped("dcp-granules.toml")).material;

    // Exact SI conversion of the values as written.
    CHECK(mcc.young_modulus == 7.5e9);
    CHECK(mcc.yield_pressure == 100e6);
    CHECK(mcc.true_density == 1560.0);
    CHECK(mcc.size.shape == SizeShape::uniform_by_volume);
    CHECK(mcc.size.min_diameter == 200e-6);
    CHECK(mcc.size.max_diameter == 710e-6);
    CHECK(lactose.size.shape == SizeShape::log_normal);
    CHECK(lactose.size.min_diameter == 90e-6);
    CHECK(lactose.size.median_diameter == 180e-6);
    CHECK(lactose.size.geometric_std == 1.6);
    CHECK(lactose.yield_pressure == 180e6);
    CHECK(starch.size.shape == SizeShape::discrete);
    REQUIRE(starch.size.classes.size() == 3);
    CHECK(starch.size.classes[0].diameter == 150e-6);
    CHECK(starch.size.classes[2].diameter == 400e-6);
    CHECK(starch.size.classes[1].volume_fraction == 0.5);
    CHECK(starch.young_modulus == 3.7e9);
    CHECK(starch.max_plastic_indentation_ratio == Approx(std::sqrt(4.0 * 0.35 / 24.0)).epsilon(1e-15));
    CHECK(dcp.size.shape == SizeShape::monodisperse);
    CHECK(dcp.size.diameter == 250e-6);
    CHECK(dcp.true_density == 2310.0);
    CHECK(dcp.delta_e_rule == DeltaERule::effective_radius);

    // The contrasts the cards exist for.
    CHECK(lactose.yield_pressure > mcc.yield_pressure);
    CHECK(starch.young_modulus < mcc.young_modulus);
    CHECK(starch.yield_pressure < mcc.yield_pressure);
    CHECK(dcp.young_modulus > lactose.young_modulus);
    CHECK(dcp.yield_pressure > lactose.yield_pressure);
    CHECK(dcp.true_density > mcc.true_density);
}

TEST_CASE("missing keys are named with what they should hold", "[material_card]") {
    struct Case {
        const char* line;
        const char* message;
    };
    const Case cases[] = {
        {"name = \"test granules\"\n", "t.toml:1: key 'name': missing (a string)"},
        {"young_modulus = \"7.5 GPa\"\n", "t.toml:1: key 'young_modulus': missing (a pressure in (0 Pa, 1e+13 Pa])"},
        {"poisson_ratio = 0.3\n", "t.toml:1: key 'poisson_ratio': missing (a dimensionless number in (-1, 0.5))"},
        {"yield_pressure = \"100 MPa\"\n", "t.toml:1: key 'yield_pressure': missing (a pressure in (0 Pa, 1e+12 Pa])"},
        {"true_density = \"1560 kg/m3\"\n", "t.toml:1: key 'true_density': missing (a density in (0 kg/m3, 30000 kg/m3])"},
        {"sliding_friction = 0.5\n", "t.toml:1: key 'sliding_friction': missing (a dimensionless number in [0, 10])"},
        {"rolling_friction = 0.05\n", "t.toml:1: key 'rolling_friction': missing (a dimensionless number in [0, 10])"},
        {"wall_friction = 0.2\n", "t.toml:1: key 'wall_friction': missing (a dimensionless number in [0, 10])"},
        {"diameter = \"400 um\"\n", "t.toml:11: key 'size.diameter': missing (a length in (0 m, 0.1 m])"},
        {"distribution = \"monodisperse\"\n",
         "t.toml:11: key 'size.distribution': missing (a string: one of \"monodisperse\", \"uniform-by-volume\", "
         "\"log-normal\", \"discrete\")"},
    };
    for (const Case& c : cases) {
        INFO(c.line);
        CHECK(error_of(edited(c.line, "")) == c.message);
    }
    CHECK_THAT(error_of(edited("max_plastic_indentation_ratio = 0.22\n", "")),
               Catch::StartsWith("t.toml:1: key 'max_plastic_indentation_ratio': give exactly one of") &&
                   Catch::Contains("(0, 1]"));
    CHECK_THAT(error_of(edited("[size]\ndistribution = \"monodisperse\"\ndiameter = \"400 um\"\n", "")),
               Catch::StartsWith("t.toml:1: key 'size': missing table [size]"));
    // A misspelt required key: the message points at the likely typo.
    CHECK(error_of(edited("wall_friction =", "wall_fricton =")) ==
          "t.toml:1: key 'wall_friction': missing (a dimensionless number in [0, 10]); is 'wall_fricton' on line 9 "
          "a misspelling of it?");
}

TEST_CASE("unknown keys get a did-you-mean", "[material_card]") {
    CHECK(error_of(edited("wall_friction = 0.2\n", "wall_friction = 0.2\ndelta_e_rul = \"per-particle\"\n")) ==
          "t.toml:10: key 'delta_e_rul': unknown key (did you mean 'delta_e_rule'?)");
    CHECK(error_of(edited("wall_friction = 0.2\n", "wall_friction = 0.2\nhistory_gap_rato = 0.1\n")) ==
          "t.toml:10: key 'history_gap_rato': unknown key (did you mean 'history_gap_ratio'?)");
    CHECK(error_of(edited("diameter = \"400 um\"\n", "diameter = \"400 um\"\nmax_diameter = \"500 um\"\n")) ==
          "t.toml:14: key 'size.max_diameter': unknown key (did you mean 'diameter'?)");
    CHECK(error_of(edited("wall_friction = 0.2\n", "wall_friction = 0.2\ncolour = \"white\"\n")) ==
          "t.toml:10: key 'colour': unknown key");
    CHECK(error_of(edited("wall_friction = 0.2\n", "wall_friction = 0.2\nrolling = \"constant torque\"\n")) ==
          "t.toml:10: key 'rolling': \"constant torque\" is not one of \"spring-limited\", \"constant-torque\" "
          "(did you mean \"constant-torque\"?)");
}

TEST_CASE("wrong unit dimension names the key, its line and the allowed range", "[material_card]") {
    CHECK(error_of(edited("\"7.5 GPa\"", "\"5 mm\"")) ==
          "t.toml:2: key 'young_modulus': cannot read quantity \"5 mm\": this is a length, expected a pressure such as "
          "\"120 MPa\", \"7.5 GPa\" (allowed: a pressure in (0 Pa, 1e+13 Pa])");
    CHECK_THAT(error_of(edited("\"1560 kg/m3\"", "\"1.56 g/cm2\"")),
               Catch::StartsWith("t.toml:5: key 'true_density': cannot read quantity \"1.56 g/cm2\"") &&
                   Catch::Contains("expected a density") && Catch::Contains("(0 kg/m3, 30000 kg/m3]"));
    CHECK_THAT(error_of(edited("\"400 um\"", "\"400 MPa\"")),
               Catch::StartsWith("t.toml:13: key 'size.diameter': cannot read quantity \"400 MPa\"") &&
                   Catch::Contains("allowed: a length in (0 m, 0.1 m]"));
    CHECK_THAT(error_of(edited("poisson_ratio = 0.3", "poisson_ratio = \"0.3 Pa\"")),
               Catch::StartsWith("t.toml:3: key 'poisson_ratio'") && Catch::Contains("expected a dimensionless number") &&
                   Catch::Contains("(-1, 0.5)"));
    CHECK_THAT(error_of(edited("\"7.5 GPa\"", "\"7.5 Gpa\"")),
               Catch::StartsWith("t.toml:2: key 'young_modulus'") && Catch::Contains("did you mean \"GPa\""));
}

TEST_CASE("zero or negative moduli, densities and diameters", "[material_card]") {
    CHECK(error_of(edited("\"7.5 GPa\"", "0")) ==
          "t.toml:2: key 'young_modulus': value 0 is outside the allowed range (0 Pa, 1e+13 Pa]");
    CHECK(error_of(edited("\"7.5 GPa\"", "\"-7.5 GPa\"")) ==
          "t.toml:2: key 'young_modulus': value -7.5e+09 is outside the allowed range (0 Pa, 1e+13 Pa]");
    CHECK(error_of(edited("\"100 MPa\"", "\"0 MPa\"")) ==
          "t.toml:4: key 'yield_pressure': value 0 is outside the allowed range (0 Pa, 1e+12 Pa]");
    CHECK(error_of(edited("\"100 MPa\"", "\"8 GPa\"")) == "t.toml:4: key 'yield_pressure': must be below young_modulus (7.5e+09 Pa)");
    CHECK(error_of(edited("\"1560 kg/m3\"", "-1560")) ==
          "t.toml:5: key 'true_density': value -1560 is outside the allowed range (0 kg/m3, 30000 kg/m3]");
    CHECK(error_of(edited("sliding_friction = 0.5", "sliding_friction = -0.1")) ==
          "t.toml:7: key 'sliding_friction': value -0.1 is outside the allowed range [0, 10]");
    CHECK(error_of(edited("\"400 um\"", "\"0 um\"")) ==
          "t.toml:13: key 'size.diameter': value 0 is outside the allowed range (0 m, 0.1 m]");
    CHECK(error_of(edited("\"400 um\"", "\"20 cm\"")) ==
          "t.toml:13: key 'size.diameter': value 0.2 is outside the allowed range (0 m, 0.1 m]");
}

TEST_CASE("Poisson ratio outside (-1, 0.5)", "[material_card]") {
    for (const char* nu : {"0.5", "-1", "0.7", "-1.5", "2"}) {
        INFO(nu);
        CHECK(error_of(edited("poisson_ratio = 0.3", std::string("poisson_ratio = ") + nu)) ==
              fmt::format("t.toml:3: key 'poisson_ratio': value {} is outside the allowed range (-1, 0.5)", nu));
    }
    for (const char* nu : {"0.499", "-0.99", "0"}) {
        INFO(nu);
        CHECK(read(edited("poisson_ratio = 0.3", std::string("poisson_ratio = ") + nu)).material.poisson_ratio ==
              std::stod(nu));
    }
}

TEST_CASE("NaN and inf in a card", "[material_card]") {
    struct Case {
        const char *from, *to, *key;
        int line;
    };
    const Case cases[] = {
        {"\"7.5 GPa\"", "nan", "young_modulus", 2},       {"\"7.5 GPa\"", "inf", "young_modulus", 2},
        {"\"7.5 GPa\"", "-inf", "young_modulus", 2},      {"poisson_ratio = 0.3", "poisson_ratio = nan", "poisson_ratio", 3},
        {"\"100 MPa\"", "+inf", "yield_pressure", 4},     {"\"1560 kg/m3\"", "\"nan kg/m3\"", "true_density", 5},
        {"max_plastic_indentation_ratio = 0.22", "max_plastic_indentation_ratio = nan", "max_plastic_indentation_ratio", 6},
        {"wall_friction = 0.2", "wall_friction = inf", "wall_friction", 9},
        {"\"400 um\"", "\"inf um\"", "size.diameter", 13},
    };
    for (const Case& c : cases) {
        INFO(c.to);
        const std::string msg = error_of(edited(c.from, c.to));
        CHECK_THAT(msg, Catch::StartsWith(fmt::format("t.toml:{}: key '{}': ", c.line, c.key)) &&
                            (Catch::Contains("must be finite") || Catch::Contains("not a finite number")) &&
                            Catch::Contains("allowed: a "));
    }
}

TEST_CASE("κe giving δe < δy is refused for every contact type", "[material_card]") {
    // Equal 400 um spheres, per-particle rule: pair and punch both need κe ≥ wall_threshold.
    const Material m = read(good_card).material;
    const double threshold = wall_threshold(m);
    REQUIRE(threshold == Approx(3.632e-4).epsilon(1e-3));  // (π·100e6·0.91/15e9)²

    const std::string below = edited("= 0.22", fmt::format("= {:.6g}", 0.5 * threshold));
    const std::string msg = error_of(below);
    CHECK_THAT(msg, Catch::StartsWith("t.toml:6: key 'max_plastic_indentation_ratio': κe = ") &&
                        Catch::Contains("below the yield overlap") && Catch::Contains("particle–particle") &&
                        Catch::Contains(fmt::format("κe must be at least {:.4g}", threshold)));
    // Just above: accepted; δe = δy exactly is plain Hertz and allowed.
    CHECK_NOTHROW(read(edited("= 0.22", fmt::format("= {:.17g}", 1.001 * threshold))));

    // The effective-radius rule gives the pair δe = κe R* with E* halved: it needs 4× the wall value.
    std::string effective = edited("wall_friction = 0.2\n", "wall_friction = 0.2\ndelta_e_rule = \"effective-radius\"\n");
    effective = edited("= 0.22", fmt::format("= {:.6g}", 2.0 * threshold), effective);
    CHECK_THAT(error_of(effective), Catch::StartsWith("t.toml:6: key 'max_plastic_indentation_ratio'") &&
                                        Catch::Contains("particle–particle") &&
                                        Catch::Contains(fmt::format("κe must be at least {:.4g}", 4.0 * threshold)));

    // Polydisperse, per-particle: the smallest granule against the largest binds,
    // κe ≥ threshold · 2 R_large / (R_small + R_large).
    std::string poly = edited("distribution = \"monodisperse\"\ndiameter = \"400 um\"\n",
                              "distribution = \"uniform-by-volume\"\nmin_diameter = \"200 um\"\nmax_diameter = \"710 um\"\n");
    poly = edited("= 0.22", fmt::format("= {:.6g}", 1.2 * threshold), poly);
    CHECK_THAT(error_of(poly), Catch::Contains("smallest and largest sizes") &&
                                   Catch::Contains(fmt::format("κe must be at least {:.4g}", threshold * 2.0 * 710.0 / 910.0)));
}

TEST_CASE("κe check against the die wall (check_cap_against_yield with a die diameter)", "[material_card]") {
    // The concave die wall has R* = R/√(1 − R/Rd) > R, so its δy is larger while δe = κe R stays:
    // a card that passes for pairs and punches can fail against a narrow die.
    Material m = read(good_card).material;  // R = 200 um
    const double threshold = wall_threshold(m);
    m.max_plastic_indentation_ratio = 1.2 * threshold;
    CHECK_NOTHROW(check_cap_against_yield(m, "die.toml:6"));
    CHECK_NOTHROW(check_cap_against_yield(m, "die.toml:6", 10e-3));  // 10 mm die: factor 1.01
    const double die = 0.8e-3;                                       // Rd = 2R: factor √2
    const std::string msg = error_of_call([&] { check_cap_against_yield(m, "die.toml:6", die); });
    CHECK_THAT(msg, Catch::StartsWith("die.toml:6: key 'max_plastic_indentation_ratio': κe = ") &&
                        Catch::Contains("particle–die-wall contacts") &&
                        Catch::Contains(fmt::format("κe must be at least {:.4g}", threshold / std::sqrt(0.5))));
    // With enough κe it passes the same die.
    m.max_plastic_indentation_ratio = 1.5 * threshold;
    CHECK_NOTHROW(check_cap_against_yield(m, "die.toml:6", die));
    // The key named is the one the card used.
    m.max_plastic_indentation_ratio = 1.2 * threshold;
    CHECK_THAT(error_of_call([&] { check_cap_against_yield(m, "p.toml:6", die, "intragranular_porosity"); }),
               Catch::StartsWith("p.toml:6: key 'intragranular_porosity'"));
    // A die no wider than the granules is refused rather than silently skipped.
    CHECK_THAT(error_of_call([&] { check_cap_against_yield(m, "die.toml:6", 0.4e-3); }),
               Catch::StartsWith("die.toml:6: the die diameter 0.0004 m is not larger than the largest granule (0.0004 m)"));
    // Shipped cards in a narrow die still hold (their κe is far above δy).
    const Material mcc = load_material_card(shipped("mcc-granules.toml")).material;
    CHECK_NOTHROW(check_cap_against_yield(mcc, "mcc", 1.5e-3));
}

TEST_CASE("provenance is required for every value", "[material_card]") {
    CHECK_THAT(error_of(good_card.substr(0, good_card.find("[provenance]"))),
               Catch::StartsWith("t.toml:1: key 'provenance': missing table [provenance]"));
    CHECK(error_of(edited("wall_friction = \"assumed\"\n", "")) ==
          "t.toml:15: key 'provenance.wall_friction': missing: every value needs its source or \"assumed\"");
    CHECK(error_of(edited("size = \"assumed\"\n", "")) ==
          "t.toml:15: key 'provenance.size': missing: every value needs its source or \"assumed\"");
    CHECK(error_of(edited("max_plastic_indentation_ratio = \"assumed\"\n", "")) ==
          "t.toml:15: key 'provenance.max_plastic_indentation_ratio': missing: every value needs its source or \"assumed\"");
    CHECK(error_of(edited("young_modulus = \"assumed\"", "young_modulus = \"  \"")) ==
          "t.toml:16: key 'provenance.young_modulus': empty provenance: give a source or \"assumed\"");
    CHECK(error_of(edited("young_modulus = \"assumed\"", "young_modulus = 3")) ==
          "t.toml:16: key 'provenance.young_modulus': expected a string");
    CHECK(error_of(edited("size = \"assumed\"\n", "size = \"assumed\"\nshear_modulus = \"assumed\"\n")) ==
          "t.toml:25: key 'provenance.shear_modulus': provenance for a key the card does not set");
    // A misspelt provenance entry is reported at its own line, with the key it was meant for.
    CHECK(error_of(edited("wall_friction = \"assumed\"", "wall_fricton = \"assumed\"")) ==
          "t.toml:23: key 'provenance.wall_fricton': provenance for a key the card does not set "
          "(did you mean 'wall_friction'?)");
    // An optional value, once set, needs provenance too.
    CHECK(error_of(edited("wall_friction = 0.2\n", "wall_friction = 0.2\nhistory_gap_ratio = 0.1\n")) ==
          "t.toml:16: key 'provenance.history_gap_ratio': missing: every value needs its source or \"assumed\"");
}

TEST_CASE("size distribution errors", "[material_card]") {
    const std::string mono = "distribution = \"monodisperse\"\ndiameter = \"400 um\"\n";
    auto with_size = [&](const std::string& size) { return edited(mono, size); };

    CHECK(error_of(with_size("distribution = \"lognormal\"\n")) ==
          "t.toml:12: key 'size.distribution': \"lognormal\" is not one of \"monodisperse\", \"uniform-by-volume\", "
          "\"log-normal\", \"discrete\" (did you mean \"log-normal\"?)");
    CHECK_THAT(error_of(with_size("distribution = \"monodisperse\"\ndiamter = \"400 um\"\n")),
               Catch::StartsWith("t.toml:11: key 'size.diameter': missing (a length in (0 m, 0.1 m])") &&
                   Catch::Contains("'diamter' on line 13"));
    // Sieve limits.
    CHECK(error_of(with_size("distribution = \"uniform-by-volume\"\nmin_diameter = \"700 um\"\nmax_diameter = \"200 um\"\n")) ==
          "t.toml:14: key 'size.max_diameter': must exceed min_diameter (0.0007 m)");
    CHECK(error_of(with_size("distribution = \"uniform-by-volume\"\nmin_diameter = \"200 um\"\n")) ==
          "t.toml:11: key 'size.max_diameter': missing (a length in (0 m, 0.1 m])");
    // Log-normal.
    const std::string lognormal =
        "distribution = \"log-normal\"\nmin_diameter = \"90 um\"\nmax_diameter = \"400 um\"\n"
        "median_diameter = \"180 um\"\ngeometric_std = 1.6\n";
    const Material ln = read(with_size(lognormal)).material;
    CHECK(ln.size.shape == SizeShape::log_normal);
    CHECK(ln.size.median_diameter == 180e-6);
    CHECK(error_of(with_size(edited("geometric_std = 1.6", "geometric_std = 1", lognormal))) ==
          "t.toml:16: key 'size.geometric_std': value 1 is outside the allowed range (1, 10]");
    CHECK_THAT(error_of(with_size(edited("\"180 um\"", "\"5 mm\"", lognormal))),
               Catch::StartsWith("t.toml:15: key 'size.median_diameter': must lie within a factor 3 of the sieve limits"));
    CHECK(error_of(with_size(edited("median_diameter = \"180 um\"\n", "", lognormal))) ==
          "t.toml:11: key 'size.median_diameter': missing (a length in (0 m, 0.1 m])");
    // Discrete classes.
    const std::string discrete =
        "distribution = \"discrete\"\ndiameters = [\"150 um\", \"250 um\", \"400 um\"]\nvolume_fractions = [0.25, 0.5, 0.25]\n";
    const Material d = read(with_size(discrete)).material;
    REQUIRE(d.size.classes.size() == 3);
    CHECK(d.size.classes[1].diameter == 250e-6);
    CHECK(d.size.classes[2].volume_fraction == 0.25);
    CHECK(error_of(with_size(edited("[0.25, 0.5, 0.25]", "[0.25, 0.5, 0.2]", discrete))) ==
          "t.toml:14: key 'size.volume_fractions': must sum to 1 (they sum to 0.95)");
    CHECK(error_of(with_size(edited("[0.25, 0.5, 0.25]", "[0.5, 0.5]", discrete))) ==
          "t.toml:14: key 'size.volume_fractions': needs one entry per diameter (3 diameters, 2 fractions)");
    CHECK(error_of(with_size(edited("[0.25, 0.5, 0.25]", "[0, 0.75, 0.25]", discrete))) ==
          "t.toml:14: key 'size.volume_fractions': value 0 is outside the allowed range (0, 1]");
    CHECK(error_of(with_size(edited("\"250 um\"", "\"-250 um\"", discrete))) ==
          "t.toml:13: key 'size.diameters': value -0.00025 is outside the allowed range (0 m, 0.1 m]");
    CHECK_THAT(error_of(with_size(edited("\"250 um\"", "\"250 kg\"", discrete))),
               Catch::StartsWith("t.toml:13: key 'size.diameters': cannot read quantity \"250 kg\": this is a mass"));
    CHECK(error_of(with_size(edited("[\"150 um\", \"250 um\", \"400 um\"]", "[]", edited("[0.25, 0.5, 0.25]", "[]", discrete)))) ==
          "t.toml:14: key 'size.volume_fractions': must sum to 1 (they sum to 0)");
    CHECK(error_of(with_size("distribution = \"discrete\"\n")) ==
          "t.toml:11: key 'size.diameters': missing (a list of length in (0 m, 0.1 m])");
    CHECK(error_of(edited("[size]\ndistribution", "size = 3\n[sizes]\ndistribution")) ==
          "t.toml:11: key 'size': expected a table ([size])");
}

TEST_CASE("a missing card file is an input error naming the file", "[material_card]") {
    CHECK(error_of_call([] { load_material_card("models/materials/no-such-card.toml"); }) ==
          "models/materials/no-such-card.toml: cannot open card (no such file or not readable)");
    CHECK_THAT(error_of_call([] { read_material_card(parse_card("name = \"x\"\nyoung_modulus = \n", "m.toml")); }),
               Catch::StartsWith("m.toml:2:") && Catch::Contains("malformed TOML"));
}

TEST_CASE("mutated cards are read or refused with an InputError, never anything else", "[material_card]") {
    // Seeded random edits of a valid card: delete, duplicate or replace one to three characters.
    std::mt19937 rng(7);
    const std::string junk = "=\"[]0.5e-#\n ,x";
    int accepted = 0, refused = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string text = good_card;
        std::uniform_int_distribution<int> edits(1, 3);
        for (int e = edits(rng); e > 0; --e) {
            std::uniform_int_distribution<std::size_t> at(0, text.size() - 1), kind(0, 2), with(0, junk.size() - 1);
            const std::size_t p = at(rng);
            switch (kind(rng)) {
            case 0: text.erase(p, 1); break;
            case 1: text.insert(p, 1, text[p]); break;
            default: text[p] = junk[with(rng)]; break;
            }
        }
        try {
            read(text);
            ++accepted;
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::StartsWith("t.toml"));  // every message names the file
            CHECK(std::string(e.what()).find('\n') == std::string::npos);  // one line
            ++refused;
        }
    }
    CHECK(accepted > 0);
    CHECK(refused > 0);
}
