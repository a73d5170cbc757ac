// `granpress curve` end to end: the closed form of DESIGN 1.6 through the binary, the CSV columns
// and JSON keys of DESIGN 3.1, and the exit codes of DESIGN 3.
#include <catch2/catch.hpp>

#include "granpress/io/scenario_card.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include <gsl/gsl_integration.h>
#include <nlohmann/json.hpp>

#include "granpress/io/csv.hpp"
#include "granpress/medium/kinematics.hpp"

namespace fs = std::filesystem;
using granpress::medium::stretch_factor;

namespace {

fs::path scratch() {
    const fs::path dir = fs::temp_directory_path() / ("granpress_curve_cli_" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir;
}

int run(const std::string& arguments, std::string* stderr_text = nullptr) {
    const fs::path err = scratch() / "stderr.txt";
    const std::string command = std::string(GRANPRESS_BINARY) + " " + arguments + " >/dev/null 2>" + err.string();
    const int status = std::system(command.c_str());
    if (stderr_text) {
        std::ifstream in(err);
        stderr_text->assign(std::istreambuf_iterator<char>(in), {});
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Hertz {
    double radius, modulus, stretch;
};
double hertz_integrand(double c, void* data) {
    const auto* p = static_cast<const Hertz*>(data);
    const double s = stretch_factor(p->stretch, c);
    const double overlap = 2.0 * p->radius * (1.0 - s);  // all Z0 contacts touching at D0
    const double force = (4.0 / 3.0) * p->modulus * std::sqrt(0.5 * p->radius) * std::pow(overlap, 1.5);
    const double cos_theta = p->stretch * c / s;
    return force * 2.0 * p->radius * s * cos_theta * cos_theta;
}

}  // namespace

TEST_CASE("curve --model hertz, frictionless, linear closure slope 0 equals the closed form to 1e-4", "[cli][medium]") {
    const fs::path csv = scratch() / "hertz.csv", json = scratch() / "hertz.json";
    REQUIRE(run("curve --material tests/data/frictionless-granules.toml --model hertz --closure linear "
                "--coordination-slope 0 --initial-coordination 6 --initial-density 0.64 --to-pressure '200 MPa' "
                "--unload --integrator cvode --out " + csv.string() + " --json " + json.string()) == 0);
    const auto data = granpress::io::read_csv(csv.string());
    for (const char* column : {"relative_density", "axial_pressure_Pa", "radial_pressure_Pa", "lower_punch_pressure_Pa",
                               "coordination_number", "fraction_plastic", "fraction_capped", "phase"})
        CHECK(data.column(column) >= 0);
    const auto density = data.numbers("relative_density");
    const auto pressure = data.numbers("axial_pressure_Pa");
    REQUIRE(density.size() > 100);
    const double modulus = 7.5e9 / (2.0 * (1.0 - 0.09)), radius = 200e-6;
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
    double worst = 0.0;
    for (std::size_t i = 0; i < density.size(); ++i) {
        if (pressure[i] <= 0.0) continue;
        Hertz p{radius, modulus, 0.64 / density[i]};
        gsl_function f{hertz_integrand, &p};
        double integral = 0.0, error = 0.0;
        gsl_integration_qag(&f, 0.0, 1.0, 0.0, 1e-12, 1000, GSL_INTEG_GAUSS61, w, &integral, &error);
        const double exact = 3.0 * density[i] * 6.0 / (8.0 * std::numbers::pi * radius * radius * radius) * integral;
        worst = std::max(worst, std::abs(pressure[i] - exact) / exact);
    }
    gsl_integration_workspace_free(w);
    CHECK(worst < 1e-4);  // elastic: loading and unloading on the same curve

    std::ifstream in(json);
    const auto summary = nlohmann::json::parse(in);
    CHECK(summary["max_relative_density"].get<double>() > 0.64);
    CHECK(summary["elastic_recovery"].get<double>() > 0.0);
    CHECK(summary.contains("heckel"));
    CHECK(summary["heckel"].contains("yield_pressure_Pa"));
    CHECK(summary["heckel"].contains("fit_range_Pa"));
    CHECK(summary["kawakita"].contains("a"));
    CHECK(summary["kawakita"].contains("b"));
    CHECK(summary["timing"]["solve_seconds"].get<double>() > 0.0);
    CHECK(summary["solver"]["name"] == "cvode");
    CHECK(summary["solver"].contains("steps"));
    CHECK(summary["solver"].contains("events"));
    CHECK(summary["inputs"]["model"] == "hertz");
}

TEST_CASE("curve on the MCC card and the small scenario: load to the card's target pressure and unload", "[cli][medium]") {
    const fs::path csv = scratch() / "mcc.csv", json = scratch() / "mcc.json";
    REQUIRE(run("curve --material models/materials/mcc-granules.toml --scenario models/scenarios/die-small.toml "
                "--coordination-slope 0 --out " + csv.string() + " --json " + json.string()) == 0);
    std::ifstream in(json);
    const auto summary = nlohmann::json::parse(in);
    const auto scenario = granpress::io::load_scenario_card("models/scenarios/die-small.toml");
    CHECK(summary["peak_pressure_Pa"].get<double>() == Approx(*scenario.protocol.target_pressure).epsilon(1e-6));
    CHECK(summary["elastic_recovery"].get<double>() > 0.0);
    CHECK(summary["solver"]["name"] == "cohortwise");  // the default solver
    CHECK(summary["inputs"]["integrator"] == "cohortwise");
    // The die is echoed as the scenario card gives it.
    CHECK(summary["inputs"]["die"]["diameter_m"].get<double>() == Approx(scenario.die.diameter).epsilon(1e-15));
    const auto data = granpress::io::read_csv(csv.string());
    const auto upper = data.numbers("upper_punch_pressure_Pa"), lower = data.numbers("lower_punch_pressure_Pa");
    bool janssen = false;
    for (std::size_t i = 0; i < upper.size(); ++i) janssen = janssen || (lower[i] > 0.0 && lower[i] < upper[i]);
    CHECK(janssen);  // wall friction carries part of the load on loading
}

TEST_CASE("curve errors: unreachable target and unknown [medium] key exit with code 2", "[cli][medium]") {
    std::string message;
    CHECK(run("curve --material tests/data/frictionless-granules.toml --to-density 1.7", &message) == 2);
    CHECK_THAT(message, Catch::Contains("above what the affine model represents"));
    CHECK(run("curve --material tests/data/frictionless-granules.toml --model hertz --to-pressure '1000 GPa'", &message) == 2);
    CHECK_THAT(message, Catch::Contains("cannot be reached"));
    const fs::path card = scratch() / "typo.toml";
    std::ofstream(card) << "[die]\ndiameter = \"10 mm\"\nparticle_count = 5000\n[protocol]\ntarget_pressure = \"200 MPa\"\n"
                           "[medium]\ninitial_density = 0.64\ncoordination_slop = 3\n";
    CHECK(run("curve --material tests/data/frictionless-granules.toml --scenario " + card.string(), &message) == 2);
    CHECK_THAT(message, Catch::Contains("typo.toml:8") && Catch::Contains("coordination_slop") &&
                            Catch::Contains("did you mean 'coordination_slope'"));
}
