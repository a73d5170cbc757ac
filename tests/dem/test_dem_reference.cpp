// The reference scenario (≈ 5,000 granules, 10 mm die): several minutes, so labelled slow.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "granpress/io/csv.hpp"
#include "granpress/material/process.hpp"

namespace fs = std::filesystem;

TEST_CASE("granpress dem runs the reference scenario", "[dem][slow]") {
    const fs::path dir = fs::temp_directory_path() / ("granpress-dem-reference-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string command = std::string(GRANPRESS_BINARY) +
                                " dem --material models/materials/mcc-granules.toml --scenario "
                                "models/scenarios/die-reference.toml --threads 2 --out-dir " + dir.string() + " > /dev/null";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    std::ifstream in(dir / "summary.json");
    const auto json = nlohmann::json::parse(in);
    CHECK(json["particle_count"].get<long>() == 5000);
    CHECK(json["initial_density"].get<double>() > 0.45);
    CHECK(json["initial_density"].get<double>() < 0.7);
    const double peak = json["peak_pressure_Pa"];
    CHECK(peak >= 200e6);
    const auto curve = granpress::io::read_csv((dir / "curve.csv").string());
    CHECK(curve.numbers("upper_punch_pressure_Pa").back() < granpress::unloading_end_fraction * peak);
    CHECK(json["quasi_static"]["inertial_number_at_peak"].get<double>() < 1e-2);
    fs::remove_all(dir);
}
