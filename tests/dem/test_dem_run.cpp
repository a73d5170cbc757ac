// `granpress dem` end to end on the small scenario, against the golden curve in data/reference/,
// and the exit codes of bad input (2) and an unstable time step (3).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "granpress/core/error.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/dem_card.hpp"
#include "granpress/io/scenario_card.hpp"
#include "granpress/material/process.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run_binary(const std::string& arguments) {
    const int status = std::system((std::string(GRANPRESS_BINARY) + " " + arguments).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST_CASE("granpress dem runs the small scenario end to end and matches the golden curve", "[dem][cli][golden][long]") {
    // The command recorded in data/reference/die-small/README.md (output directory aside).
    const fs::path dir = fresh_dir("granpress-dem-small");
    const std::string command_args = "dem --material models/materials/mcc-granules.toml --scenario "
                                     "models/scenarios/die-small.toml --threads 2 --out-dir " + dir.string() + " > /dev/null";
    REQUIRE(run_binary(command_args) == 0);
    for (const char* f : {"curve.csv", "summary.json", "particles.pvd", "particles_0000.vtu", "contacts_0000.csv",
                          "filled_bed.csv", "filled_bed.lammps"})
        CHECK(fs::exists(dir / f));
    const auto curve = granpress::io::read_csv((dir / "curve.csv").string());
    const std::vector<std::string> issue_columns{
        "time_s", "punch_position_m", "relative_density", "upper_punch_pressure_Pa", "lower_punch_pressure_Pa",
        "die_wall_pressure_Pa", "coordination_number", "mechanical_coordination_number", "fraction_plastic",
        "fraction_capped", "kinetic_energy_J", "phase"};
    REQUIRE(curve.header.size() >= issue_columns.size());
    CHECK(std::vector<std::string>(curve.header.begin(), curve.header.begin() + 12) == issue_columns);
    const auto pressure = curve.numbers("upper_punch_pressure_Pa");
    const auto json = nlohmann::json::parse(slurp(dir / "summary.json"));
    const double peak = json["peak_pressure_Pa"];
    CHECK(peak >= *granpress::io::load_scenario_card("models/scenarios/die-small.toml").protocol.target_pressure);
    // Unloading ended at the effective medium's threshold (DESIGN 1.6).
    CHECK(pressure.back() < granpress::unloading_end_fraction * peak);
    CHECK(curve.cells.back()[11] == "unloading");
    for (const char* key : {"initial_density", "initial_coordination", "neighbour_count", "timing", "energy", "damping",
                            "quasi_static", "stability"})
        CHECK(json.contains(key));
    CHECK(json["initial_density"].get<double>() > 0.4);
    CHECK(json["initial_density"].get<double>() < 0.7);
    // Golden regression: same build, same command, same bits (the engine's result does not depend
    // on the thread count either: per-contact forces summed per particle in a fixed order).
    const fs::path golden = "data/reference/die-small/curve.csv";
    REQUIRE(fs::exists(golden));
    CHECK(slurp(dir / "curve.csv") == slurp(golden));
    fs::remove_all(dir);
}

TEST_CASE("granpress dem: bad [dem] keys exit 2, an unstable time step exits 3", "[dem][cli]") {
    const fs::path dir = fresh_dir("granpress-dem-bad");
    fs::create_directories(dir);
    auto card = [&](const std::string& name, const std::string& dem) {
        const fs::path p = dir / name;
        std::ofstream(p) << "[die]\ndiameter = \"2 mm\"\nparticle_count = 40\n[protocol]\ntarget_pressure = \"50 MPa\"\n"
                            "punch_speed = \"0.05 m/s\"\n[dem]\n" << dem;
        return p.string();
    };
    const std::string material = "--material models/materials/mcc-granules.toml";
    CHECK(run_binary("dem " + material + " --scenario " + card("typo.toml", "time_step_factr = 0.1\n") + " --out-dir " +
                     (dir / "a").string() + " 2> /dev/null") == 2);
    CHECK(run_binary("dem " + material + " --scenario " + card("range.toml", "density_scaling = 0.5\n") + " --out-dir " +
                     (dir / "b").string() + " 2> /dev/null") == 2);
    // A bed loaded with half the Rayleigh time: the per-particle bound stops it (DESIGN 1.7).
    const std::string unstable = card("unstable.toml", "time_step_factor = 0.5\ndensity_scaling = 1e4\n");
    const fs::path log = dir / "unstable.log";
    CHECK(run_binary("dem " + material + " --scenario " + unstable + " --out-dir " + (dir / "c").string() + " 2> " +
                     log.string()) == 3);
    const std::string message = slurp(log);
    CHECK(message.find("particle") != std::string::npos);
    CHECK(message.find("safe time step") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "c" / "curve.csv"));  // nothing half-written under a final name
    fs::remove_all(dir);
}

TEST_CASE("granpress dem --packing starts from the bed another run wrote", "[dem][cli]") {
    const fs::path dir = fresh_dir("granpress-dem-packing");
    fs::create_directories(dir);
    const fs::path card = dir / "tiny.toml";
    std::ofstream(card) << "[die]\ndiameter = \"2 mm\"\nparticle_count = 40\n[protocol]\ntarget_pressure = \"5 MPa\"\n"
                           "punch_speed = \"0.05 m/s\"\n[dem]\ntime_step_factor = 0.02\ndensity_scaling = 1e4\n";
    const std::string base = "dem --material models/materials/mcc-granules.toml --scenario " + card.string();
    REQUIRE(run_binary(base + " --out-dir " + (dir / "first").string() + " > /dev/null") == 0);
    REQUIRE(run_binary(base + " --packing " + (dir / "first" / "filled_bed.csv").string() + " --out-dir " +
                       (dir / "second").string() + " > /dev/null") == 0);
    const auto first = nlohmann::json::parse(slurp(dir / "first" / "summary.json"));
    const auto second = nlohmann::json::parse(slurp(dir / "second" / "summary.json"));
    CHECK(second["from_packing"].get<bool>());
    CHECK(second["particle_count"] == first["particle_count"]);
    // Same spheres, same punch: the same fill density to round-off of the CSV (17 digits).
    CHECK(second["initial_density"].get<double>() == Approx(first["initial_density"].get<double>()).epsilon(1e-12));
    fs::remove_all(dir);
}

TEST_CASE("the [dem] section is read with ranges and names the file and line", "[dem][io]") {
    using namespace granpress;
    const std::string base = "[die]\ndiameter = \"4 mm\"\nparticle_count = 10\n[protocol]\ntarget_pressure = \"1 MPa\"\n";
    const auto ok = io::read_scenario_card(io::parse_card(
        base + "[dem]\nseed = 9\ntime_step_factor = 0.03\ndensity_scaling = 100\nsnapshot_densities = [0.7, 0.8]\n"
               "normal_model = \"hertz\"\ngravity = \"0 m/s2\"\n",
        "ok.toml"));
    const dem::RunSettings s = io::read_dem_section(ok.dem);
    CHECK(s.seed == 9);
    CHECK(s.time_step_factor == 0.03);
    CHECK(s.density_scaling == 100.0);
    CHECK(s.snapshot_densities == std::vector<double>{0.7, 0.8});
    CHECK(s.normal_model == NormalModel::hertz);
    CHECK(s.gravity == 0.0);
    const auto bad = io::read_scenario_card(io::parse_card(base + "[dem]\nskin = 0.1\n", "bad.toml"));
    try {
        io::read_dem_section(bad.dem);
        FAIL("unknown key accepted");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("bad.toml:7") != std::string::npos);
    }
}
