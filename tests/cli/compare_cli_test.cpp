// `granpress compare` end to end on a tiny die: DEM is run, the medium started from its state,
// and every output is read back (compare.csv, metrics.json, non_affinity.csv, the calibrated
// closure card); an existing DEM run is reused and gives the same table.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "granpress/io/card.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/medium_card.hpp"
#include "run_granpress.hpp"

using namespace granpress;
using namespace granpress::test;

TEST_CASE("compare runs DEM and the medium from the same state, outputs read back", "[cli][compare]") {
    Scratch scratch("compare");
    const auto out = scratch.dir / "out";
    Run r = run_granpress("compare --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml "
                          "--threads 2 --calibrate --out-dir " + quoted(out.string()), scratch);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto table = io::read_csv((out / "compare.csv").string());
    for (const char* c : {"relative_density", "dem_axial_pressure_Pa", "medium_linear_axial_pressure_Pa",
                          "medium_shell_axial_pressure_Pa", "dem_coordination_number", "medium_shell_coordination_number"})
        CHECK(table.column(c) >= 0);
    const auto density = table.numbers("relative_density");
    REQUIRE(density.size() > 100);
    for (std::size_t i = 1; i < density.size(); ++i) REQUIRE(density[i] > density[i - 1]);

    const auto metrics = nlohmann::json::parse(slurp(out / "metrics.json"));
    const double d0 = metrics["dem"]["initial_density"].get<double>();
    const auto dem = nlohmann::json::parse(slurp(out / "dem" / "summary.json"));
    CHECK(d0 == dem["initial_density"].get<double>());
    for (const char* closure : {"linear", "neighbour-shell"})
        for (const char* q : {"axial_pressure", "radial_pressure", "coordination_number"}) {
            INFO(closure << " " << q);
            const auto& m = metrics["closures"][closure][q];
            CHECK(m["rms_relative_error"].contains("0.70-0.85"));
            CHECK(m["max_relative_error"].contains("0.85-end"));
        }
    CHECK(metrics["closures"]["linear"]["speed_up_over_dem"].get<double>() > 1.0);

    const auto affinity = io::read_csv((out / "non_affinity.csv").string());
    std::size_t snapshots = 0;  // ten bins in cos θ0 for every snapshot after the fill (D = 0.70, peak, end)
    for (const auto& s : dem["snapshots"]) snapshots += s["label"] != "fill";
    CHECK(snapshots >= 1);
    CHECK(affinity.numbers("contacts").size() == 10 * snapshots);

    // The calibrated closure is a [medium] card the medium reads.
    const auto closure = io::load_card((out / "closure.toml").string());
    medium::MediumSettings settings;
    io::read_medium_card(*closure.subtable("medium"), settings);
    CHECK(settings.closure.kind == medium::ClosureKind::neighbour_shell);
    CHECK(settings.initial_density == Approx(d0).epsilon(1e-5));
    CHECK(settings.closure.table_count.size() >= 2);

    // ... and that `granpress curve --closure-file` accepts.
    r = run_granpress("curve --material models/materials/mcc-granules.toml --to-pressure '50 MPa' --closure-file " +
                          quoted((out / "closure.toml").string()) + " --json " + quoted((scratch.dir / "c.json").string()),
                      scratch);
    REQUIRE(r.exit_code == 0);
    const auto curve = nlohmann::json::parse(slurp(scratch.dir / "c.json"));
    CHECK(curve["inputs"]["closure"] == "neighbour-shell");
    CHECK(curve["inputs"]["initial_density"].get<double>() == Approx(d0).epsilon(1e-5));

    // The same DEM run, reused: the same table.
    const auto again = scratch.dir / "again";
    r = run_granpress("compare --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml --dem-run " +
                          quoted((out / "dem").string()) + " --out-dir " + quoted(again.string()),
                      scratch);
    REQUIRE(r.exit_code == 0);
    CHECK(slurp(again / "compare.csv") == slurp(out / "compare.csv"));

    // A closure from --calibrate replaces this run's own: the medium runs once, with the file's Z0 and slope.
    const auto transfer = scratch.dir / "transfer";
    r = run_granpress("compare --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml "
                      "--dem-run " + quoted((out / "dem").string()) + " --closure-file " +
                          quoted((out / "closure-linear.toml").string()) + " --out-dir " + quoted(transfer.string()),
                      scratch);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto transferred = nlohmann::json::parse(slurp(transfer / "metrics.json"));
    CHECK(transferred["closure_source"] == (out / "closure-linear.toml").string());
    CHECK(transferred["closures"].size() == 1);
    CHECK(transferred["headline_closure"] == "linear");
    const auto transfer_table = io::read_csv((transfer / "compare.csv").string());
    CHECK(transfer_table.column("medium_linear_axial_pressure_Pa") >= 0);
    CHECK(transfer_table.column("medium_shell_axial_pressure_Pa") < 0);
    // That linear closure holds from the fill: from a later start density it is refused, naming the right one.
    r = run_granpress("compare --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml "
                      "--dem-run " + quoted((out / "dem").string()) + " --start-density 0.7 --closure-file " +
                          quoted((out / "closure-linear.toml").string()) + " --out-dir " + quoted(transfer.string()),
                      scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("gives Z0 at D = ") && Catch::Contains("use --start-density"));

    r = run_granpress("compare --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml --dem-run " +
                          quoted(scratch.dir.string()) + " --out-dir " + quoted(again.string()),
                      scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("summary.json"));
}
