// `granpress fit single-granule` end to end: synthetic platen data with known E and Py are
// written to CSV, fitted by the binary, and read back from its JSON.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "granpress/analysis/single_granule_fit.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/material_card.hpp"
#include "run_granpress.hpp"

using namespace granpress;
using namespace granpress::test;

TEST_CASE("fit single-granule recovers the card's E and Py from data generated with them", "[cli]") {
    Scratch scratch("fit_single");
    const auto card = io::load_material_card("models/materials/mcc-granules.toml");
    const double radius = 250e-6;
    analysis::PlatenTest test;
    for (int i = 0; i <= 40; ++i) test.displacement.push_back(20e-6 * i / 40.0);
    for (int i = 1; i <= 20; ++i) test.displacement.push_back(20e-6 * (1.0 - 0.01 * i));
    test.force = analysis::platen_force(card.material, radius, NormalModel::thornton_ning_capped, test.displacement);
    io::CsvTable table{{"displacement_m", "force_N"}, {}};
    for (std::size_t i = 0; i < test.force.size(); ++i) table.add_row({test.displacement[i], test.force[i]});
    io::write_csv((scratch.dir / "granule.csv").string(), table);

    const auto json = scratch.dir / "fit.json";
    const Run r = run_granpress("fit single-granule --data " + quoted((scratch.dir / "granule.csv").string()) +
                                " --material models/materials/mcc-granules.toml --radius '250 um' --json " +
                                quoted(json.string()),
                            scratch);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto summary = nlohmann::json::parse(slurp(json));
    CHECK(summary["young_modulus_Pa"].get<double>() == Approx(card.material.young_modulus).epsilon(1e-5));
    CHECK(summary["yield_pressure_Pa"].get<double>() == Approx(card.material.yield_pressure).epsilon(1e-6));
    const auto interval = summary["confidence_interval_95"]["yield_pressure_Pa"];
    CHECK(interval[0].get<double>() <= summary["yield_pressure_Pa"].get<double>());
    CHECK(interval[1].get<double>() >= summary["yield_pressure_Pa"].get<double>());
}

TEST_CASE("fit single-granule: bad data end with exit code 2 and a message", "[cli]") {
    Scratch scratch("fit_bad");
    const auto few = scratch.write("few.csv", "displacement_m,force_N\n0,0\n1e-6,0.01\n");
    Run r = run_granpress("fit single-granule --data " + quoted(few.string()) +
                          " --material models/materials/mcc-granules.toml", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("at least 5"));
    const auto text = scratch.write("text.csv", "displacement_m,force_N\n0,0\n1e-6,abc\n2e-6,1\n3e-6,2\n4e-6,3\n");
    r = run_granpress("fit single-granule --data " + quoted(text.string()) + " --material models/materials/mcc-granules.toml",
                  scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("text.csv:3"));
    const auto missing = scratch.write("cols.csv", "u,F\n0,0\n");
    r = run_granpress("fit single-granule --data " + quoted(missing.string()) + " --material models/materials/mcc-granules.toml",
                  scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("displacement_m"));
}

TEST_CASE("fit bed: a profile in MPa, or a bad phase, ends with exit code 2", "[cli]") {
    Scratch scratch("fit_bed_bad");
    const auto mpa = scratch.write("mpa.csv", "relative_density,axial_pressure_Pa\n0.7,10\n0.75,20\n0.8,40\n0.85,80\n0.9,150\n");
    Run r = run_granpress("fit bed --data " + quoted(mpa.string()) + " --material models/materials/mcc-granules.toml", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("in MPa"));
    const auto phase = scratch.write("phase.csv", "relative_density,axial_pressure_Pa,phase\n0.7,1e7,load\n0.75,2e7,lod\n");
    r = run_granpress("fit bed --data " + quoted(phase.string()) + " --material models/materials/mcc-granules.toml", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("phase.csv:3"));
    r = run_granpress("fit bed --data " + quoted(phase.string()) + " --material models/materials/mcc-granules.toml --free Q", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("allowed: Py, kappa_e, E"));
}
