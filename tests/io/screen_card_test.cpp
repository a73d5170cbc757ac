// Screening grid cards: the cartesian product in a fixed order, each row validated through the
// material-card reader (a failing row keeps its reason), a wrong grid rejected whole.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "granpress/core/error.hpp"
#include "granpress/io/screen_card.hpp"

using namespace granpress;
namespace fs = std::filesystem;

namespace {
std::string write_grid(const std::string& name, const std::string& body) {
    const fs::path dir = fs::temp_directory_path() / "granpress_screen_card_test";
    fs::create_directories(dir);
    const fs::path path = dir / name;
    const std::string root = fs::current_path().string();
    std::ofstream(path) << "base = \"" << root << "/models/materials/mcc-granules.toml\"\n"
                        << "scenario = \"" << root << "/models/scenarios/die-small.toml\"\n"
                        << body;
    return path.string();
}
}  // namespace

TEST_CASE("A grid is the cartesian product of its axes, last axis fastest", "[io][screen]") {
    const auto grid = io::load_screen_card(write_grid("product.toml", R"(
[vary]
young_modulus = ["5 GPa", "10 GPa"]
yield_pressure = { from = "50 MPa", to = "150 MPa", steps = 3 }
[targets]
pressures = ["100 MPa"]
)"));
    REQUIRE(grid.rows.size() == 6);
    REQUIRE(grid.input_columns == std::vector<std::string>{"young_modulus", "yield_pressure"});
    CHECK(grid.rows[0].inputs == std::vector<std::string>{"5e+09", "5e+07"});
    CHECK(grid.rows[1].inputs == std::vector<std::string>{"5e+09", "1e+08"});
    CHECK(grid.rows[5].inputs == std::vector<std::string>{"1e+10", "1.5e+08"});
    REQUIRE(grid.rows[4].formulation);
    const Material& m = grid.rows[4].formulation->components.front().material;
    CHECK(m.young_modulus == 10e9);
    CHECK(m.yield_pressure == 100e6);
    CHECK(m.poisson_ratio == 0.3);  // the rest is the base card's
    CHECK(grid.target_pressures == std::vector<double>{100e6});
}

TEST_CASE("A row the card reader rejects keeps its reason, the others go on", "[io][screen]") {
    const auto grid = io::load_screen_card(write_grid("bad-row.toml", R"(
[vary]
max_plastic_indentation_ratio = [0.22, 1e-6]
[targets]
densities = [0.8]
)"));
    REQUIRE(grid.rows.size() == 2);
    CHECK(grid.rows[0].formulation);
    CHECK_FALSE(grid.rows[1].formulation);
    CHECK_THAT(grid.rows[1].error, Catch::Contains("max_plastic_indentation_ratio"));
    CHECK_THAT(grid.rows[1].error, Catch::Contains("yield overlap"));
}

TEST_CASE("diameter makes a monodisperse bed of that size", "[io][screen]") {
    const auto grid = io::load_screen_card(write_grid("diameter.toml", R"(
[vary]
diameter = ["300 um"]
[targets]
pressures = ["100 MPa"]
)"));
    const Material& m = grid.rows.at(0).formulation->components.front().material;
    CHECK(m.size.shape == SizeShape::monodisperse);
    CHECK(m.size.diameter == 300e-6);
}

TEST_CASE("A wrong grid card is rejected whole, naming the key", "[io][screen]") {
    CHECK_THROWS_WITH(io::load_screen_card(write_grid("unknown-axis.toml", "[vary]\nyoung_modulos = [1e9]\n[targets]\npressures = [1e8]\n")),
                      Catch::Contains("young_modulos") && Catch::Contains("did you mean 'young_modulus'"));
    CHECK_THROWS_WITH(io::load_screen_card(write_grid("unit.toml", "[vary]\nyoung_modulus = [\"5 mm\"]\n[targets]\npressures = [1e8]\n")),
                      Catch::Contains("vary.young_modulus") && Catch::Contains("pressure"));
    CHECK_THROWS_WITH(io::load_screen_card(write_grid("no-targets.toml", "[vary]\nyoung_modulus = [1e9]\n")),
                      Catch::Contains("targets"));
    CHECK_THROWS_WITH(io::load_screen_card(write_grid("typo.toml", "[vary]\nyoung_modulus = [1e9]\n[targets]\npressures = [1e8]\n[extra]\n")),
                      Catch::Contains("extra") && Catch::Contains("unknown key"));
    CHECK_THROWS_WITH(io::load_screen_card(write_grid("huge.toml", R"(
[vary]
young_modulus = { from = 1e9, to = 2e9, steps = 2000 }
yield_pressure = { from = 1e7, to = 2e7, steps = 2000 }
[targets]
pressures = [1e8]
)")),
                      Catch::Contains("more than"));
}

TEST_CASE("Mixture series: mass fractions of the second component, zero fractions dropped", "[io][screen]") {
    const fs::path dir = fs::temp_directory_path() / "granpress_screen_card_test";
    fs::create_directories(dir);
    const std::string root = fs::current_path().string();
    std::ofstream(dir / "series.toml") << "scenario = \"" << root << "/models/scenarios/die-small.toml\"\n"
                                       << "[mixture]\ncomponents = [\"" << root << "/models/materials/mcc-granules.toml\", \""
                                       << root << "/models/materials/lactose-granules.toml\"]\n"
                                       << "series = { from = 0.0, to = 1.0, steps = 5 }\n[targets]\npressures = [1e8]\n";
    const auto grid = io::load_screen_card((dir / "series.toml").string());
    REQUIRE(grid.rows.size() == 5);
    REQUIRE(grid.input_columns == std::vector<std::string>{"mass_fraction_1", "mass_fraction_2"});
    CHECK(grid.rows[0].formulation->components.size() == 1);
    CHECK(grid.rows[2].formulation->components.size() == 2);
    CHECK(grid.rows[2].formulation->components[1].mass_fraction == 0.5);
    CHECK(grid.rows[4].formulation->components.front().material.name == grid.rows[3].formulation->components[1].material.name);
}
