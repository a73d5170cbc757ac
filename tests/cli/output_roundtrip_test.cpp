// Every table and summary the program writes reads back (issue 7): each CSV through the same
// reader the program uses for its inputs, every cell of a numeric column a number (never NaN),
// each JSON parsed, and files that feed another command (packings, the LAMMPS bed) accepted.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <regex>

#include <nlohmann/json.hpp>

#include "granpress/io/csv.hpp"
#include "granpress/io/packing.hpp"
#include "run_granpress.hpp"

using namespace granpress;
using namespace granpress::test;

namespace {

bool parses_as_number(const std::string& cell, double& value) {
    if (cell.empty()) return false;
    char* end = nullptr;
    value = std::strtod(cell.c_str(), &end);
    return end == cell.c_str() + cell.size();
}

// Reads `path` back and checks its shape: a header, equal row lengths (the reader's job), and
// in every column whose first cell is a number, every cell a number and none NaN. Returns it.
io::CsvData read_back(const fs::path& path) {
    INFO(path.string());
    const io::CsvData data = io::read_csv(path.string());
    REQUIRE_FALSE(data.header.empty());
    REQUIRE_FALSE(data.cells.empty());
    for (std::size_t c = 0; c < data.header.size(); ++c) {
        double value = 0.0;
        if (!parses_as_number(data.cells.front()[c], value)) continue;
        for (std::size_t r = 0; r < data.cells.size(); ++r) {
            INFO("column " << data.header[c] << ", row " << r + 2 << ": '" << data.cells[r][c] << "'");
            REQUIRE(parses_as_number(data.cells[r][c], value));
            REQUIRE_FALSE(std::isnan(value));
        }
    }
    return data;
}

nlohmann::json read_json(const fs::path& path) {
    INFO(path.string());
    return nlohmann::json::parse(slurp(path));
}
}  // namespace

TEST_CASE("round trip: contact writes a table of the path it was given", "[cli][roundtrip]") {
    const Scratch scratch("roundtrip_contact");
    const auto csv = scratch.dir / "c.csv";
    REQUIRE(run_granpress("contact " + material + " --path '0, 8 um, 3 um, 12 um, 0' --out " + quoted(csv.string()),
                          scratch).exit_code == 0);
    const io::CsvData data = read_back(csv);
    double top = 0.0;
    for (double d : data.numbers("overlap_m")) top = std::max(top, d);
    CHECK(top == Approx(12e-6).epsilon(1e-12));
}

TEST_CASE("round trip: collide --json parses, with the analytic values beside the simulated ones", "[cli][roundtrip]") {
    const Scratch scratch("roundtrip_collide");
    const Run r = run_granpress("collide " + material + " --speed '0.5 m/s' --model hertz --json", scratch);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("restitution").get<double>() == Approx(1.0).margin(1e-3));  // Hertz: elastic
    CHECK(j.at("max_overlap_m").get<double>() == Approx(j.at("analytic").at("max_overlap_m").get<double>()).epsilon(1e-3));
}

TEST_CASE("round trip: every file of a DEM run reads back and agrees with its summary", "[cli][roundtrip][dem]") {
    const Scratch scratch("roundtrip_dem");
    const auto dir = scratch.dir / "run";
    REQUIRE(run_granpress("dem " + material + " --scenario tests/data/die-tiny.toml --threads 1 --out-dir " +
                              quoted(dir.string()), scratch).exit_code == 0);
    const auto summary = read_json(dir / "summary.json");
    const long n = summary.at("particle_count").get<long>();

    const io::CsvData curve = read_back(dir / "curve.csv");
    double peak = 0.0;
    for (double p : curve.numbers("upper_punch_pressure_Pa")) peak = std::max(peak, p);
    CHECK(peak == summary.at("peak_pressure_Pa").get<double>());  // 17 digits: the same double

    int contact_tables = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("contacts_", 0) != 0) continue;
        const io::CsvData contacts = read_back(entry.path());
        for (double id : contacts.numbers("first_id")) REQUIRE((id >= 0 && id < n));
        ++contact_tables;
    }
    CHECK(contact_tables == static_cast<int>(summary.at("snapshots").size()));

    // The filled bed as a packing (what --packing reads) and as a LAMMPS data file.
    const auto packing = io::read_packing_csv((dir / "filled_bed.csv").string());
    CHECK(static_cast<long>(packing.size()) == n);
    const std::string lammps = slurp(dir / "filled_bed.lammps");
    std::smatch atoms;
    REQUIRE(std::regex_search(lammps, atoms, std::regex("\\n(\\d+) atoms\\n")));
    CHECK(std::stol(atoms[1]) == n);
    const std::size_t atoms_at = lammps.find("Atoms # sphere\n\n");
    REQUIRE(atoms_at != std::string::npos);
    std::istringstream lines(lammps.substr(atoms_at + 16));
    long id = 0, type = 0;
    double diameter = 0.0, density = 0.0, x = 0.0, y = 0.0, z = 0.0;
    for (const auto& s : packing) {
        REQUIRE(lines >> id >> type >> diameter >> density >> x >> y >> z);
        CHECK(diameter == 2.0 * s.radius);
        CHECK(x == s.position.x);
        CHECK(z == s.position.z);
    }

    // The ParaView index names files that exist, one per snapshot.
    const std::string pvd = slurp(dir / "particles.pvd");
    const std::regex file_attribute("file=\"([^\"]+)\"");
    int listed = 0;
    for (std::sregex_iterator it(pvd.begin(), pvd.end(), file_attribute), end; it != end; ++it, ++listed)
        CHECK(fs::exists(dir / (*it)[1].str()));
    CHECK(listed == contact_tables);
}
