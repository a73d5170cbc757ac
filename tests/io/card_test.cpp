// CardTable (io/card): every message names the file, the line, the key and the allowed range;
// unknown keys are caught at finish() with a "did you mean".
#include <catch2/catch.hpp>

#include "input_error_message.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "granpress/core/error.hpp"
#include "granpress/io/card.hpp"

using granpress::InputError;
using granpress::io::CardTable;
using granpress::io::closest_match;
using granpress::io::load_card;
using granpress::io::parse_card;
using granpress::io::Range;
namespace dim = granpress::dim;

namespace {
template <class F>
std::string error_of(F&& f) {
    return granpress::test::input_error_message(std::forward<F>(f));
}

const char* const sample = R"(name = "sample"
modulus = "7.5 GPa"
ratio = 0.3
count = 12
flag = true
shape = "log-normal"

[size]
diameter = "350 um"
diameters = ["150 um", "250 um", 4e-4]

[[class]]
fraction = 0.5
[[class]]
fraction = 0.5
)";
}  // namespace

TEST_CASE("values are read in SI with their units", "[card]") {
    const CardTable card = parse_card(sample, "sample.toml");
    CHECK(card.file() == "sample.toml");
    CHECK(card.string("name") == "sample");
    CHECK(card.quantity("modulus", dim::pressure, Range::positive()) == 7.5e9);
    CHECK(card.number("ratio", Range::open(-1.0, 0.5)) == 0.3);
    CHECK(card.integer("count", 1, 100) == 12);
    CHECK(card.optional_boolean("flag") == true);
    CHECK(card.string("shape", {"uniform-by-volume", "log-normal"}) == "log-normal");
    CHECK_FALSE(card.optional_quantity("absent", dim::length, Range::positive()).has_value());
    CHECK_FALSE(card.optional_integer("absent_count", 0, 5).has_value());
    CHECK_FALSE(card.optional_string("absent_name").has_value());
    CHECK_FALSE(card.subtable("absent_table").has_value());
    const auto size = card.subtable("size");
    REQUIRE(size.has_value());
    CHECK(size->section() == "size");
    CHECK(size->quantity("diameter", dim::length, Range::positive()) == 350e-6);
    const auto list = size->quantity_list("diameters", dim::length, Range::positive());
    REQUIRE(list.size() == 3);
    CHECK(list[0] == 150e-6);
    CHECK(list[1] == 250e-6);
    CHECK(list[2] == 4e-4);
    // A single value stands for a list of one.
    CHECK(size->quantity_list("diameter", dim::length, Range::positive()) == std::vector<double>{350e-6});
    const auto classes = card.table_array("class");
    REQUIRE(classes.size() == 2);
    CHECK(classes[1].section() == "class[1]");
    CHECK(classes[1].number("fraction", Range::closed(0, 1)) == 0.5);
    CHECK(card.where("ratio") == "sample.toml:3");
    CHECK(size->where("diameters") == "sample.toml:10");
}

TEST_CASE("missing file and directory", "[card]") {
    const std::string missing = error_of([] { load_card("/nonexistent/dir/card.toml"); });
    CHECK_THAT(missing, Catch::StartsWith("/nonexistent/dir/card.toml: cannot open card"));
    const std::string dir = std::filesystem::temp_directory_path().string();
    CHECK_THAT(error_of([&] { load_card(dir); }), Catch::StartsWith(dir + ": cannot open card") &&
                                                      Catch::Contains("directory"));
}

TEST_CASE("a card file on disk is read and named by its path", "[card]") {
    const auto path = std::filesystem::temp_directory_path() / "granpress_card_test_disk.toml";
    {
        std::ofstream out(path);
        out << "# comment\n\nmodulus = \"5 mm\"\n";
    }
    const CardTable card = load_card(path.string());
    CHECK(card.file() == path.string());
    CHECK_THAT(error_of([&] { card.quantity("modulus", dim::pressure, Range::positive()); }),
               Catch::StartsWith(path.string() + ":3: key 'modulus'"));
    std::filesystem::remove(path);
}

TEST_CASE("malformed TOML names file, line and column", "[card]") {
    const std::string msg = error_of([] { parse_card("name = \"x\"\nmodulus = = 3\n", "bad.toml"); });
    CHECK_THAT(msg, Catch::StartsWith("bad.toml:2:") && Catch::Contains("malformed TOML"));
    CHECK_THAT(error_of([] { parse_card("a = 1\nb = \"unterminated\n", "open.toml"); }),
               Catch::StartsWith("open.toml:2:") && Catch::Contains("malformed TOML"));
    CHECK_THAT(error_of([] { parse_card("a = 1\na = 2\n", "dup.toml"); }),
               Catch::StartsWith("dup.toml:2:") && Catch::Contains("malformed TOML"));
    CHECK_THAT(error_of([] { parse_card("[size\nd = 1\n", "hdr.toml"); }),
               Catch::StartsWith("hdr.toml:1:") && Catch::Contains("malformed TOML"));
}

TEST_CASE("unknown keys are caught at finish() with a did-you-mean", "[card]") {
    const CardTable card = parse_card("young_modulus = 1e9\nyeild_pressure = 1e8\n", "typo.toml");
    card.quantity("young_modulus", dim::pressure, Range::positive());
    card.optional_quantity("yield_pressure", dim::pressure, Range::positive());
    const std::string msg = error_of([&] { card.finish(); });
    CHECK(msg == "typo.toml:2: key 'yeild_pressure': unknown key (did you mean 'yield_pressure'?)");

    // Nothing close: no suggestion. Inside a section the key is qualified.
    const CardTable other = parse_card("[die]\ndiameter = \"10 mm\"\ncolour = \"red\"\n", "die.toml");
    const auto die = other.subtable("die");
    die->quantity("diameter", dim::length, Range::positive());
    CHECK(error_of([&] { die->finish(); }) == "die.toml:3: key 'die.colour': unknown key");

    // accept() marks a key as known without reading it.
    const CardTable accepted = parse_card("mode = \"x\"\n", "a.toml");
    accepted.accept("mode");
    CHECK_NOTHROW(accepted.finish());
}

TEST_CASE("missing keys name the key, the expected value and a likely misspelling", "[card]") {
    const CardTable card = parse_card("name = \"m\"\nyoungs_modulus = \"7 GPa\"\n", "miss.toml");
    const std::string msg = error_of([&] { card.quantity("young_modulus", dim::pressure, Range::positive()); });
    CHECK_THAT(msg, Catch::StartsWith("miss.toml:1: key 'young_modulus': missing (a pressure in > 0 Pa)") &&
                        Catch::Contains("'youngs_modulus' on line 2"));
    CHECK(error_of([&] { card.integer("count", 1, 9); }) == "miss.toml:1: key 'count': missing (an integer in [1, 9])");
    CHECK_THAT(error_of([&] { card.string("shape", {"a", "b"}); }),
               Catch::Contains("key 'shape': missing (a string: one of \"a\", \"b\")"));
    // Only a one-edit typo is suggested (a swap of neighbours counts as one); other unread keys
    // are real keys read later, not misspellings.
    const CardTable swapped = parse_card("yeild_pressure = 1\nmax_diameter = 2\nrolling_friction = 0\n", "swap.toml");
    CHECK_THAT(error_of([&] { swapped.quantity("yield_pressure", dim::pressure, Range::positive()); }),
               Catch::Contains("'yeild_pressure' on line 1 a misspelling"));
    CHECK(error_of([&] { swapped.quantity("min_diameter", dim::length, Range::positive()); }) ==
          "swap.toml:1: key 'min_diameter': missing (a length in > 0 m)");
    CHECK(error_of([&] { swapped.number("sliding_friction", Range::closed(0, 10)); }) ==
          "swap.toml:1: key 'sliding_friction': missing (a dimensionless number in [0, 10])");
    const CardTable section = parse_card("x = 1\n\n[size]\nd = 1\n", "sec.toml");
    const auto size = section.subtable("size");
    // A key missing from a section points at the section header.
    CHECK_THAT(error_of([&] { size->quantity_list("diameters", dim::length, Range::positive()); }),
               Catch::StartsWith("sec.toml:3: key 'size.diameters': missing (a list of length in > 0 m)"));
}

TEST_CASE("wrong unit dimension names key, line and allowed range", "[card]") {
    const CardTable card = parse_card("e = \"5 mm\"\n", "dim.toml");
    const std::string msg = error_of([&] { card.quantity("e", dim::pressure, Range::left_open(0.0, 1e13)); });
    CHECK_THAT(msg, Catch::StartsWith("dim.toml:1: key 'e': cannot read quantity \"5 mm\"") &&
                        Catch::Contains("this is a length, expected a pressure") &&
                        Catch::Contains("allowed: a pressure in (0 Pa, 1e+13 Pa]"));
    // Not a number nor a string at all.
    const CardTable boolean = parse_card("e = true\n", "bool.toml");
    CHECK_THAT(error_of([&] { boolean.quantity("e", dim::pressure, Range::positive()); }),
               Catch::StartsWith("bool.toml:1: key 'e': expected a pressure"));
}

TEST_CASE("values outside the range name the value and the range", "[card]") {
    const CardTable card = parse_card("a = -3\nb = 0\nc = 0.5\nd = \"-2 GPa\"\ne = 11\nf = 1.5\n", "range.toml");
    CHECK(error_of([&] { card.quantity("a", dim::pressure, Range::positive()); }) ==
          "range.toml:1: key 'a': value -3 is outside the allowed range > 0 Pa");
    CHECK(error_of([&] { card.quantity("b", dim::pressure, Range::left_open(0.0, 1e13)); }) ==
          "range.toml:2: key 'b': value 0 is outside the allowed range (0 Pa, 1e+13 Pa]");
    CHECK(error_of([&] { card.number("c", Range::open(-1.0, 0.5)); }) ==
          "range.toml:3: key 'c': value 0.5 is outside the allowed range (-1, 0.5)");
    CHECK(error_of([&] { card.quantity("d", dim::pressure, Range::positive()); }) ==
          "range.toml:4: key 'd': value -2e+09 is outside the allowed range > 0 Pa");
    CHECK(error_of([&] { card.integer("e", 1, 10); }) == "range.toml:5: key 'e': value 11 is outside the allowed range [1, 10]");
    CHECK(error_of([&] { card.integer("f", 1, 10); }) == "range.toml:6: key 'f': expected an integer in [1, 10]");
    CHECK(card.number("c", Range::closed(-1.0, 0.5)) == 0.5);  // the closed end is allowed
}

TEST_CASE("NaN and inf are refused whether TOML floats or strings", "[card]") {
    const CardTable card = parse_card("a = nan\nb = inf\nc = -inf\nd = \"nan GPa\"\ne = \"inf\"\n", "nan.toml");
    int line = 1;
    for (const char* key : {"a", "b", "c"}) {
        const std::string msg = error_of([&] { card.quantity(key, dim::pressure, Range::positive()); });
        CHECK_THAT(msg, Catch::StartsWith("nan.toml:" + std::to_string(line++) + ": key '" + key + "'") &&
                            Catch::Contains("must be finite") && Catch::Contains("allowed: a pressure in > 0 Pa"));
    }
    for (const char* key : {"d", "e"}) {
        const std::string msg = error_of([&] { card.quantity(key, dim::pressure, Range::positive()); });
        CHECK_THAT(msg, Catch::StartsWith("nan.toml:" + std::to_string(line++) + ": key '" + key + "'") &&
                            Catch::Contains("not a finite number") && Catch::Contains("allowed: a pressure in > 0 Pa"));
    }
    // Even an unbounded range refuses them.
    CHECK_THAT(error_of([&] { card.number("a", Range{}); }), Catch::Contains("must be finite"));
}

TEST_CASE("strings, booleans and tables of the wrong type", "[card]") {
    const CardTable card = parse_card("s = 3\nb = \"yes\"\nt = 1\na = 1\nshape = \"lognormal\"\n", "type.toml");
    CHECK(error_of([&] { card.string("s"); }) == "type.toml:1: key 's': expected a string");
    CHECK(error_of([&] { card.optional_boolean("b"); }) == "type.toml:2: key 'b': expected true or false");
    CHECK(error_of([&] { card.subtable("t"); }) == "type.toml:3: key 't': expected a table ([t])");
    CHECK(error_of([&] { card.table_array("a"); }) == "type.toml:4: key 'a': expected an array of tables ([[a]])");
    CHECK(error_of([&] { card.string("shape", {"uniform-by-volume", "log-normal"}); }) ==
          "type.toml:5: key 'shape': \"lognormal\" is not one of \"uniform-by-volume\", \"log-normal\" "
          "(did you mean \"log-normal\"?)");
}

TEST_CASE("Range: contains and describe", "[card]") {
    CHECK(Range::positive().contains(1e-300));
    CHECK_FALSE(Range::positive().contains(0.0));
    CHECK(Range::non_negative().contains(0.0));
    CHECK_FALSE(Range::open(-1, 0.5).contains(-1));
    CHECK(Range::left_open(0, 1).contains(1));
    CHECK_FALSE(Range{}.contains(std::numeric_limits<double>::quiet_NaN()));
    CHECK_FALSE(Range{}.contains(std::numeric_limits<double>::infinity()));
    CHECK(Range::closed(0, 10).describe(dim::none) == "[0, 10]");
    CHECK(Range::left_open(0, 0.1).describe(dim::length) == "(0 m, 0.1 m]");
    CHECK(Range::left_open(0, 3e4).describe(dim::density) == "(0 kg/m3, 30000 kg/m3]");
    CHECK(Range::non_negative().describe(dim::time) == ">= 0 s");
    CHECK(Range{}.describe(dim::none) == "any finite value");
}

TEST_CASE("closest_match finds near misses only", "[card]") {
    const std::vector<std::string> keys{"young_modulus", "poisson_ratio", "yield_pressure"};
    CHECK(closest_match("youngs_modulus", keys) == "young_modulus");
    CHECK(closest_match("poison_ratio", keys) == "poisson_ratio");
    CHECK(closest_match("yeild_pressure", keys) == "yield_pressure");
    CHECK(closest_match("density", keys).empty());
    CHECK(closest_match("x", {}).empty());
}

TEST_CASE("messages stay on one line whatever the card holds", "[card]") {
    const CardTable card = parse_card("e = \"\"\"7.5\nGpa\"\"\"\n\"odd\\nkey\" = 1\n", "ml.toml");
    const std::string msg = error_of([&] { card.quantity("e", dim::pressure, Range::positive()); });
    CHECK(msg.find('\n') == std::string::npos);
    CHECK_THAT(msg, Catch::Contains("\"7.5\\nGpa\""));
    const std::string unknown = error_of([&] { card.finish(); });
    CHECK(unknown.find('\n') == std::string::npos);
    CHECK_THAT(unknown, Catch::Contains("odd\\nkey"));
}
