// The [medium] section of a scenario card (DESIGN 3.1).
#include <catch2/catch.hpp>

#include "granpress/core/error.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/scenario_card.hpp"

using namespace granpress;

namespace {
const char* head = "[die]\ndiameter = \"10 mm\"\nparticle_count = 5000\n[protocol]\ntarget_pressure = \"200 MPa\"\n";
}

TEST_CASE("[medium] keys fill the settings, absent keys keep the defaults", "[io][medium]") {
    const auto card = io::read_scenario_card(io::parse_card(
        std::string(head) + "[medium]\ninitial_density = 0.62\nclosure = \"neighbour-shell\"\ninitial_coordination = 5.5\n"
                            "neighbour_shell_amplitude = 14.0\nneighbour_shell_exponent = 0.6\norientation_nodes = 20\n",
        "card.toml"));
    REQUIRE(card.medium);
    medium::MediumSettings s;
    io::read_medium_card(*card.medium, s);
    CHECK(s.initial_density == 0.62);
    CHECK(s.closure.kind == medium::ClosureKind::neighbour_shell);
    CHECK(s.closure.initial_coordination == 5.5);
    CHECK(s.closure.shell_amplitude == 14.0);
    CHECK(s.closure.shell_exponent == 0.6);
    CHECK(s.orientation_nodes == 20);
    CHECK(s.gap_nodes == medium::MediumSettings{}.gap_nodes);
}

TEST_CASE("[medium] errors name the file, line and key", "[io][medium]") {
    medium::MediumSettings s;
    const auto bad = io::read_scenario_card(io::parse_card(std::string(head) + "[medium]\ninitial_density = 1.2\n", "card.toml"));
    CHECK_THROWS_WITH(io::read_medium_card(*bad.medium, s), Catch::Contains("card.toml:7") && Catch::Contains("medium.initial_density"));
    const auto shell = io::read_scenario_card(io::parse_card(std::string(head) + "[medium]\nclosure = \"neighbour-shell\"\n", "card.toml"));
    CHECK_THROWS_AS(io::read_medium_card(*shell.medium, s), InputError);
    const auto closure = io::read_scenario_card(io::parse_card(std::string(head) + "[medium]\nclosure = \"linar\"\n", "card.toml"));
    CHECK_THROWS_WITH(io::read_medium_card(*closure.medium, s), Catch::Contains("did you mean \"linear\""));
}
