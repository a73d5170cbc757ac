// `granpress contact` as a user runs it: bad cards end with exit code 2 and one line on stderr
// (never a crash), a good run writes the CSV of DESIGN 3. Runs the built binary GRANPRESS_BINARY;
// the working directory is the repository root.
#include <catch2/catch.hpp>

#include "run_granpress.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace granpress::test;

namespace {

std::string shipped_card() { return slurp("models/materials/mcc-granules.toml"); }

std::string edited(const std::string& from, const std::string& to, std::string text = shipped_card()) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

// Exit code 2 and exactly one line on stderr, "granpress: error: <file>:<line>: ..." containing `parts`.
void check_bad_card(const Scratch& scratch, const std::string& file, const std::string& text,
                    std::initializer_list<std::string> parts) {
    const fs::path card = scratch.write(file, text);
    const fs::path csv = scratch.dir / (file + ".csv");
    const Run r = run_granpress("contact --material " + quoted(card.string()) + " --out " + quoted(csv.string()), scratch);
    INFO(file << ": " << r.err);
    REQUIRE(r.exited);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::StartsWith("granpress: error: " + card.string()));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.back() == '\n');
    for (const std::string& p : parts) CHECK_THAT(r.err, Catch::Contains(p));
    CHECK_FALSE(fs::exists(csv));  // nothing written under the final name
}

}  // namespace

TEST_CASE("granpress contact: bad cards exit 2 with one line naming file, line, key and range", "[cli]") {
    const Scratch scratch("bad_cards");
    check_bad_card(scratch, "malformed.toml", "name = \"x\"\nyoung_modulus = = 3\n", {"malformed.toml:2:", "malformed TOML"});
    check_bad_card(scratch, "unknown.toml", edited("wall_friction = 0.2\n", "wall_friction = 0.2\ndelta_e_rul = \"per-particle\"\n"),
                   {"unknown.toml:14:", "'delta_e_rul'", "unknown key", "did you mean 'delta_e_rule'"});
    check_bad_card(scratch, "missing.toml", edited("poisson_ratio = 0.3\n", ""),
                   {"missing.toml:1:", "'poisson_ratio'", "missing", "(-1, 0.5)"});
    check_bad_card(scratch, "dimension.toml", edited("\"7.5 GPa\"", "\"5 mm\""),
                   {"dimension.toml:5:", "'young_modulus'", "this is a length, expected a pressure", "(0 Pa, 1e+13 Pa]"});
    check_bad_card(scratch, "zero.toml", edited("\"7.5 GPa\"", "0"),
                   {"zero.toml:5:", "'young_modulus'", "value 0 is outside the allowed range (0 Pa, 1e+13 Pa]"});
    check_bad_card(scratch, "negative.toml", edited("\"7.5 GPa\"", "\"-7.5 GPa\""),
                   {"negative.toml:5:", "'young_modulus'", "(0 Pa, 1e+13 Pa]"});
    check_bad_card(scratch, "nu.toml", edited("poisson_ratio = 0.3", "poisson_ratio = 0.5"),
                   {"nu.toml:6:", "'poisson_ratio'", "value 0.5 is outside the allowed range (-1, 0.5)"});
    check_bad_card(scratch, "nu_low.toml", edited("poisson_ratio = 0.3", "poisson_ratio = -1"),
                   {"nu_low.toml:6:", "'poisson_ratio'", "(-1, 0.5)"});
    check_bad_card(scratch, "kappa.toml", edited("max_plastic_indentation_ratio = 0.22", "max_plastic_indentation_ratio = 1e-6"),
                   {"kappa.toml:9:", "'max_plastic_indentation_ratio'", "below the yield overlap", "κe must be at least"});
    check_bad_card(scratch, "nan.toml", edited("\"7.5 GPa\"", "nan"), {"nan.toml:5:", "'young_modulus'", "must be finite"});
    check_bad_card(scratch, "inf.toml", edited("\"100 MPa\"", "inf"), {"inf.toml:7:", "'yield_pressure'", "must be finite"});
    check_bad_card(scratch, "nanstr.toml", edited("\"1560 kg/m3\"", "\"nan kg/m3\""),
                   {"nanstr.toml:8:", "'true_density'", "not a finite number"});
    check_bad_card(scratch, "provenance.toml", edited("wall_friction = \"assumed", "wall_fricton = \"assumed"),
                   {"provenance.toml:28:", "'provenance.wall_fricton'", "did you mean 'wall_friction'"});
    check_bad_card(scratch, "noprovenance.toml", edited("wall_friction = \"assumed", "# wall_friction = \"assumed"),
                   {"noprovenance.toml:20:", "'provenance.wall_friction'", "missing", "source or \"assumed\""});
    check_bad_card(scratch, "size.toml", edited("\"710 um\"", "\"100 um\""),
                   {"size.toml:18:", "'size.max_diameter'", "must exceed min_diameter"});
    check_bad_card(scratch, "shape.toml", edited("\"uniform-by-volume\"", "\"uniform\""),
                   {"shape.toml:16:", "'size.distribution'", "is not one of"});
}

TEST_CASE("granpress contact: missing card, directory and bad flags exit 2 without a crash", "[cli]") {
    const Scratch scratch("bad_flags");
    const std::string missing = (scratch.dir / "no-such-card.toml").string();
    Run r = run_granpress("contact --material " + quoted(missing), scratch);
    REQUIRE(r.exited);
    CHECK(r.exit_code == 2);
    CHECK(r.err == "granpress: error: " + missing + ": cannot open card (no such file or not readable)\n");

    r = run_granpress("contact --material " + quoted(scratch.dir.string()), scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("directory"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);

    const std::string card = "--material models/materials/mcc-granules.toml ";
    for (const char* flags : {"--radius '5 MPa'", "--radius '0 um'", "--path '0, 8 um, nan um'", "--path '0'",
                                     "--path '0, -3 um'", "--path '0, 3 furlong'", "--model foo", "--steps 0",
                                     "--against moon", "--radius '100 um' --path '0, 150 um'",
                              "--plot never.png"}) {
        INFO(flags);
        r = run_granpress("contact " + card + flags, scratch);  // stdout: no half-done CSV either
        REQUIRE(r.exited);
        CHECK(r.exit_code == 2);
        CHECK_FALSE(r.err.empty());
        CHECK(r.out.empty());
    }
    r = run_granpress("contact", scratch);  // --material is required
    CHECK(r.exit_code == 2);
}

TEST_CASE("granpress contact: a good run writes the CSV of DESIGN 3 for every shipped card", "[cli]") {
    const Scratch scratch("good");
    const std::set<std::string> regimes{"elastic", "plastic", "unloading", "capped", "separated"};
    for (const char* name : {"mcc-granules", "lactose-granules", "starch-granules", "dcp-granules"}) {
        for (const char* against : {"particle", "wall"}) {
            INFO(name << " against " << against);
            const fs::path csv = scratch.dir / (std::string(name) + "-" + against + ".csv");
            const Run r = run_granpress(std::string("contact --material models/materials/") + name + ".toml --against " +
                                        against + " --path '0, 8 um, 3 um, 12 um, 0' --steps 50 --out " +
                                        quoted(csv.string()),
                                    scratch);
            REQUIRE(r.exited);
            REQUIRE(r.exit_code == 0);
            CHECK(r.err.empty());
            CHECK_THAT(r.out, Catch::Contains("wrote " + csv.string()));
            std::istringstream lines(slurp(csv));
            std::string line;
            REQUIRE(std::getline(lines, line));
            CHECK(line == "overlap_m,force_N,stiffness_N_per_m,regime");
            int rows = 0;
            double max_force = 0.0;
            std::set<std::string> seen;
            while (std::getline(lines, line)) {
                std::istringstream row(line);
                std::string overlap, force, stiffness, regime;
                REQUIRE(std::getline(row, overlap, ','));
                REQUIRE(std::getline(row, force, ','));
                REQUIRE(std::getline(row, stiffness, ','));
                REQUIRE(std::getline(row, regime));
                CHECK(regimes.count(regime) == 1);
                const double f = std::stod(force);
                CHECK(f >= 0.0);
                max_force = std::max(max_force, f);
                CHECK(std::stod(overlap) >= 0.0);
                CHECK(std::stod(overlap) <= 12e-6 * (1 + 1e-12));
                seen.insert(regime);
                ++rows;
            }
            CHECK(rows == 4 * 50 + 1);      // four segments of 50 steps and the start point
            CHECK(max_force > 0.0);         // 12 um of overlap carries load
            CHECK(seen.count("separated"));  // the path starts and ends at zero overlap
            CHECK(seen.count("unloading") + seen.count("capped") > 0);
        }
    }
}
