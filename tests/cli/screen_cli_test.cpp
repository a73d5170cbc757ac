// `granpress screen` as a user runs it: the table does not depend on the thread count, a failing
// row is reported in its status column, an interruption leaves a .partial table and exit 130.
#include <catch2/catch.hpp>

#include "granpress/io/csv.hpp"
#include "run_granpress.hpp"

using namespace granpress;
using namespace granpress::test;

namespace {
std::string grid_text(const std::string& vary) {
    const std::string root = fs::current_path().string();
    return "base = \"" + root + "/models/materials/mcc-granules.toml\"\nscenario = \"" + root +
           "/models/scenarios/die-small.toml\"\n[vary]\nsliding_friction = [0.0]\nwall_friction = [0.0]\n" + vary +
           "\n[targets]\npressures = [\"50 MPa\", \"100 MPa\"]\ndensities = [0.8]\n";
}
}  // namespace

TEST_CASE("screen: same table with 1 and 2 threads, a bad row is reported and the table goes on", "[cli][screen]") {
    Scratch scratch("screen_threads");
    const auto grid = scratch.write("grid.toml", grid_text("yield_pressure = [\"60 MPa\", \"90 MPa\", \"120 MPa\"]\n"
                                                           "max_plastic_indentation_ratio = [0.22, 1e-6]"));
    const auto one = scratch.dir / "one.csv", two = scratch.dir / "two.csv";
    Run r = run_granpress("screen --grid " + quoted(grid.string()) + " --threads 1 --out " + quoted(one.string()), scratch);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = run_granpress("screen --grid " + quoted(grid.string()) + " --threads 2 --out " + quoted(two.string()) +
                          " --markdown " + quoted((scratch.dir / "t.md").string()),
                      scratch);
    REQUIRE(r.exit_code == 0);
    REQUIRE(slurp(one) == slurp(two));
    const auto table = io::read_csv(one.string());
    REQUIRE(table.cells.size() == 6);
    const int status = table.column("status");
    CHECK(table.cells[0][static_cast<std::size_t>(status)] == "ok");
    CHECK_THAT(table.cells[1][static_cast<std::size_t>(status)], Catch::Contains("bad input"));
    // Density at 50 MPa is below density at 100 MPa on every good row.
    const auto d50 = table.column("density_at_50MPa"), d100 = table.column("density_at_100MPa");
    for (std::size_t i = 0; i < 6; i += 2)
        CHECK(std::stod(table.cells[i][static_cast<std::size_t>(d50)]) < std::stod(table.cells[i][static_cast<std::size_t>(d100)]));
}

TEST_CASE("screen: SIGINT leaves a .partial table, no final table, exit 130", "[cli][screen]") {
    Scratch scratch("screen_interrupt");
    // Rows enough to outlast the second before the signal many times over (2000 rows took under a second
    // on two threads once the cohort-wise march ran in lanes).
    const auto grid = scratch.write("grid.toml", grid_text("yield_pressure = { from = \"50 MPa\", to = \"150 MPa\", steps = 40000 }"));
    const auto out = scratch.dir / "t.csv";
    const Run r = run_granpress("screen --grid " + quoted(grid.string()) + " --threads 2 --out " + quoted(out.string()) +
                                    " 2>" + quoted((scratch.dir / "screen.err").string()) + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; exit $?",
                                scratch);
    INFO(r.err);
    CHECK(r.exit_code == 130);
    CHECK_FALSE(fs::exists(out));
    REQUIRE(fs::exists(out.string() + ".partial"));
    const auto partial = io::read_csv(out.string() + ".partial");
    CHECK(partial.cells.size() > 0);
    CHECK(partial.cells.size() < 40000);
}

TEST_CASE("screen --dem-check runs DEM beside the medium on the extreme rows", "[cli][screen][long]") {
    Scratch scratch("screen_dem");
    const std::string root = fs::current_path().string();
    const auto grid = scratch.write("grid.toml", "base = \"" + root + "/models/materials/mcc-granules.toml\"\nscenario = \"" +
                                                     root + "/tests/data/die-tiny.toml\"\n[vary]\nyield_pressure = "
                                                     "[\"60 MPa\", \"90 MPa\", \"120 MPa\"]\n[targets]\npressures = "
                                                     "[\"20 MPa\"]\ndensities = [0.7]\n");
    const auto out = scratch.dir / "t.csv";
    const Run r = run_granpress("screen --grid " + quoted(grid.string()) + " --dem-check 2 --out " + quoted(out.string()), scratch);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto table = io::read_csv(out.string());
    const auto status = static_cast<std::size_t>(table.column("dem_status"));
    const auto peak_density = static_cast<std::size_t>(table.column("max_relative_density"));
    REQUIRE(table.cells.size() == 3);
    // The rows of the lowest and the highest peak density of the medium are checked, the third is not.
    // (Under the capped law the peak density need not be monotone in Py: the cap stiffens soft contacts.)
    std::size_t lowest = 0, highest = 0;
    for (std::size_t i = 1; i < 3; ++i) {
        if (std::stod(table.cells[i][peak_density]) < std::stod(table.cells[lowest][peak_density])) lowest = i;
        if (std::stod(table.cells[i][peak_density]) > std::stod(table.cells[highest][peak_density])) highest = i;
    }
    REQUIRE(lowest != highest);
    for (std::size_t i = 0; i < 3; ++i)
        CHECK(table.cells[i][status] == (i == lowest || i == highest ? "ok" : "not run"));
    const auto dem_d = static_cast<std::size_t>(table.column("dem_density_at_20MPa"));
    // Of the two checked rows, the softer granule (lower Py, the lower row index) compacts further in DEM too.
    const std::size_t softer = std::min(lowest, highest), stiffer = std::max(lowest, highest);
    CHECK(std::stod(table.cells[softer][dem_d]) > std::stod(table.cells[stiffer][dem_d]));
}
