// Packings in and out and the ParaView files of the DEM run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "granpress/io/packing.hpp"
#include "granpress/io/vtu.hpp"

namespace fs = std::filesystem;
using namespace granpress;

TEST_CASE("a packing written as CSV reads back to the same doubles, and the LAMMPS file lists every sphere", "[dem][io]") {
    std::vector<dem::SphereSpec> bed{{{1e-4, -2e-4, 3.3e-4}, 1.234567890123e-4}, {{0.1 / 3.0, 0.0, 1e-3}, 2.5e-4}};
    const fs::path dir = fs::temp_directory_path() / ("granpress-packing-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    io::write_packing_csv((dir / "bed.csv").string(), bed);
    const auto back = io::read_packing_csv((dir / "bed.csv").string());
    REQUIRE(back.size() == 2);
    CHECK(back[1].position.x == bed[1].position.x);
    CHECK(back[0].radius == bed[0].radius);
    io::write_lammps_data((dir / "bed.lammps").string(), bed, 2e-3, 1e-3, 1560.0, "test");
    std::ifstream in(dir / "bed.lammps");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("2 atoms") != std::string::npos);
    CHECK(text.find("Atoms # sphere") != std::string::npos);
    CHECK(text.find("\n2 1 0.00050000000000000001 1560") != std::string::npos);  // id type diameter density
    fs::remove_all(dir);
}

TEST_CASE("a VTU snapshot holds every particle and its fields", "[dem][io]") {
    dem::ParticleSnapshot s;
    s.position = {{0, 0, 0}, {1e-3, 0, 0}};
    s.velocity = {{0, 0, 1}, {0, 0, -1}};
    s.radius = {1e-4, 2e-4};
    s.coordination = {1, 1};
    s.max_overlap_ratio = {0.01, 0.005};
    s.stress = {{}, {}};
    const fs::path p = fs::temp_directory_path() / ("granpress-" + std::to_string(::getpid()) + ".vtu");
    io::write_particles_vtu(p.string(), s);
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("NumberOfPoints=\"2\"") != std::string::npos);
    for (const char* field : {"radius_m", "velocity_m_per_s", "coordination_number", "max_overlap_ratio", "stress_Pa"})
        CHECK(text.find(field) != std::string::npos);
    fs::remove(p);
}
