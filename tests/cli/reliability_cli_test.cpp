// Issue 7 through the binary: requests too large for memory are refused before allocation
// (exit 2, with the estimate), a diverged DEM state stops with exit 3 and no final curve.
#include <catch2/catch.hpp>

#include "run_granpress.hpp"

using namespace granpress::test;

TEST_CASE("granpress dem: 10^8 granules are refused with the memory estimate, before filling", "[cli][memory]") {
    const Scratch scratch("dem_memory");
    std::string card = slurp("tests/data/die-tiny.toml");
    card.replace(card.find("particle_count = 120"), 20, "particle_count = 100000000");
    const auto scenario = scratch.write("huge.toml", card);
    const Run r = run_granpress("dem " + material + " --scenario " + quoted(scenario.string()) + " --out-dir " +
                                    quoted((scratch.dir / "run").string()),
                                scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("a DEM bed of 100000000 granules needs about") && Catch::Contains("GiB available"));
}

TEST_CASE("granpress curve: cohorts or a scan grid beyond memory are refused with the estimate", "[cli][memory]") {
    const Scratch scratch("curve_memory");
    const std::string base = "curve " + material + " --to-pressure '100 MPa' --size-classes 64 --orientation-nodes 1024";
    const Run cohorts = run_granpress(base + " --coordination-slope 12 --gap-nodes 1024", scratch);
    CHECK(cohorts.exit_code == 2);
    CHECK_THAT(cohorts.err, Catch::Contains("cohorts (4096 size pair types x 1025 gap nodes x 1024 orientation nodes) needs about") &&
                                Catch::Contains("reduce size_classes, gap_nodes or orientation_nodes"));
    // The scan grid is the cohort-by-cohort integrators' store (cohorts x nodes); the default cohortwise
    // solver keeps one state per cohort and never needs it.
    const Run scan = run_granpress(base + " --points 100000 --integrator cvode", scratch);
    CHECK(scan.exit_code == 2);
    CHECK_THAT(scan.err, Catch::Contains("the cohort-by-cohort pass") && Catch::Contains("reduce the node counts or --points"));
}

TEST_CASE("granpress dem: spheres through each other stop the run with exit 3, naming them, no final curve",
          "[cli][health]") {
    const Scratch scratch("dem_overlap");
    const auto packing = scratch.write("packing.csv",
                                       "x_m,y_m,z_m,radius_m\n"
                                       "0,0,0.0002,0.0002\n"
                                       "0.00015,0,0.0002,0.0002\n"
                                       "0.0006,0.0002,0.0002,0.0002\n");
    const auto run = scratch.dir / "run";
    const Run r = run_granpress("dem " + material + " --scenario tests/data/die-tiny.toml --packing " +
                                    quoted(packing.string()) + " --out-dir " + quoted(run.string()),
                                scratch);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Catch::Contains("particles 0 and 1 overlap by 0.00025 m, more than the radius 0.0002 m"));
    CHECK_FALSE(fs::exists(run / "curve.csv"));
}
