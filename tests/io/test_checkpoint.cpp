// The checkpoint file (issue 7): a state encoded and decoded is the same to the last bit, and a
// damaged, truncated, foreign or future-version file is refused with its name and the reason.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <unistd.h>

#include <fmt/format.h>

#include "granpress/io/checkpoint.hpp"
#include "granpress/io/crc32.hpp"
#include "input_error_message.hpp"

using namespace granpress;
using namespace granpress::io;

namespace {

// A state with every field set, from a seeded generator; doubles include the awkward ones
// (negative zero, infinities, a NaN, subnormals), which must come back as the same bits.
struct Filler {
    std::mt19937_64 rng{2024};
    long n = 0;
    double number() {
        static const double special[] = {-0.0, std::numeric_limits<double>::infinity(),
                                         -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::denorm_min(), 1.0 / 3.0};
        return ++n % 17 == 0 ? special[(n / 17) % 6] : std::uniform_real_distribution<double>(-1e3, 1e3)(rng);
    }
    Vec3 vec() { return {number(), number(), number()}; }
    std::vector<Vec3> vecs(std::size_t k) {
        std::vector<Vec3> v(k);
        for (auto& x : v) x = vec();
        return v;
    }
    std::vector<double> numbers(std::size_t k) {
        std::vector<double> v(k);
        for (auto& x : v) x = number();
        return v;
    }
    dem::ContactHistory history() {
        dem::ContactHistory h;
        h.normal.max_overlap = number();
        h.normal.branch = {number(), number()};
        h.tangential = {vec(), number()};
        h.rolling.torque = vec();
        return h;
    }
    std::vector<contact::Regime> regimes(std::size_t k) {
        std::vector<contact::Regime> v(k);
        for (auto& r : v) r = static_cast<contact::Regime>(rng() % 5);
        return v;
    }
    dem::CurveRow row(const char* phase) {
        dem::CurveRow r;
        double* fields[] = {&r.bed.time, &r.bed.punch_position, &r.bed.relative_density, &r.bed.upper_punch_pressure,
                            &r.bed.die_wall_pressure, &r.bed.fraction_capped, &r.bed.elastic_energy};
        for (double* f : fields) *f = number();
        r.bed.contacts = static_cast<long>(rng() % 1000);
        r.phase = phase;
        r.inertial_number = std::numeric_limits<double>::infinity();
        r.punch_work = number();
        return r;
    }
};

DemCheckpoint sample_checkpoint() {
    Filler f;
    DemCheckpoint c;
    c.granpress_version = GRANPRESS_VERSION;
    c.inputs.material_path = "models/materials/mcc-granules.toml";
    c.inputs.material_text = "name = \"x\"\n# a card's text, kept whole\n";
    c.inputs.scenario_path = "s.toml";
    c.inputs.scenario_text = std::string("binary \0 safe", 13);
    c.inputs.packing = std::vector<dem::SphereSpec>{{f.vec(), 1e-4}, {f.vec(), 2e-4}};
    c.inputs.packing_path = "bed.csv";
    c.inputs.seed = 42;
    c.inputs.time_step_factor = 0.02;
    c.inputs.model = "hertz";
    c.inputs.threads = 2;
    c.inputs.checkpoint_every = 30.0;

    const std::size_t n = 7;
    dem::SimulationState& s = c.run.simulation;
    s.settings.time_step = 1e-8;
    s.settings.gravity = f.vec();
    s.settings.normal_model = NormalModel::thornton_ning;
    s.settings.rebuild_every = 13;
    s.walls.enabled = {true, false, true};
    s.walls.upper_z = f.number();
    s.walls.upper_velocity = -0.02;
    auto& p = s.particles;
    p.position = f.vecs(n);
    p.velocity = f.vecs(n);
    p.angular_velocity = f.vecs(n);
    p.force = f.vecs(n);
    p.torque = f.vecs(n);
    p.radius = f.numbers(n);
    p.mass = f.numbers(n);
    p.inertia = f.numbers(n);
    // A consistent store (offsets and lists) from the store's own rebuild, then every field set.
    s.pairs.rebuild({{0, 1}, {0, 5}, {1, 2}, {2, 6}, {3, 4}, {4, 6}}, n);
    const std::size_t m = s.pairs.size();
    for (auto& h : s.pairs.history) h = f.history();
    for (auto& forces : s.pairs.forces) forces = {f.vec(), f.vec(), f.vec(), f.number()};
    s.pairs.normal_force = f.numbers(m);
    s.pairs.regime = f.regimes(m);
    for (auto& w : s.wall) {
        w.particle.resize(n);
        for (std::size_t i = 0; i < n; ++i) w.particle[i] = static_cast<std::uint32_t>(i);
        w.history.resize(n);
        for (auto& h : w.history) h = f.history();
        w.normal_force = f.numbers(n);
        w.regime = f.regimes(n);
    }
    s.position_at_rebuild = f.vecs(n);
    s.stability_ratio = f.numbers(n);
    s.wall_force = {f.number(), f.number(), f.number()};
    s.time = f.number();
    s.punch_work = f.number();
    s.steps = 123456;
    s.rebuilds = 77;
    s.contact_evaluations = 99999999999L;

    dem::DieRunProgress& g = c.run.progress;
    g.phase = dem::RunPhase::unloading;
    g.phase_steps = 4321;
    g.result.particle_count = static_cast<long>(n);
    g.result.time_step = f.number();
    g.result.fill = {f.number(), 8000, f.number(), f.number()};
    g.result.filled_bed = {{f.vec(), f.number()}};
    g.result.initial = f.row("x").bed;
    g.result.neighbours.distance_ratio = f.numbers(3);
    g.result.neighbours.all = f.numbers(3);
    g.result.neighbours.interior = f.numbers(3);
    g.result.neighbours.interior_particles = 2;
    g.result.peak_pressure = f.number();
    g.result.min_stable_time_step = f.number();
    g.result.warnings = {"relative density reached 1.01", ""};
    g.settling = {{f.number(), 50, f.number(), f.number()}, f.number(), f.number()};
    g.reference.position = f.vecs(n);
    g.reference.walls.upper_z = f.number();
    g.sample_interval = 119;
    g.dwell_steps = 400;
    g.work_at_start = f.number();
    g.initial_height = f.number();
    g.next_snapshot = 1;
    g.loading_rows = {f.row("loading")};
    c.curve = {f.row("loading"), f.row("dwell"), f.row("unloading")};
    c.snapshots = {{0, "fill", f.number(), 0.45, 0.0}, {1, "D=0.700", f.number(), 0.7, 3e6}};
    c.wall_seconds = 12.5;
    c.resumes = 3;
    return c;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

TEST_CASE("CRC-32 gives the standard check value", "[io][checkpoint]") {
    CHECK(crc32("123456789") == 0xCBF43926u);
    CHECK(crc32("") == 0u);
}

TEST_CASE("a checkpoint encoded and decoded is the same state, bit for bit", "[io][checkpoint]") {
    const DemCheckpoint c = sample_checkpoint();
    const std::string bytes = encode_checkpoint(c);
    const DemCheckpoint back = decode_checkpoint(bytes, "memory");
    // Every field is encoded (the codec's static_asserts keep it so): encoding the decoded state
    // again gives the same bytes, NaN payloads and signed zeros included.
    CHECK(encode_checkpoint(back) == bytes);
    const auto &s = c.run.simulation, &t = back.run.simulation;
    CHECK(same_bits(s.particles.position, t.particles.position));
    CHECK(same_bits(s.particles.torque, t.particles.torque));
    CHECK(same_bits(s.position_at_rebuild, t.position_at_rebuild));
    CHECK(s.pairs.first == t.pairs.first);
    CHECK(s.pairs.second == t.pairs.second);
    CHECK(s.pairs.particle_entry == t.pairs.particle_entry);
    CHECK(std::memcmp(s.pairs.history.data(), t.pairs.history.data(), s.pairs.history.size() * sizeof(dem::ContactHistory)) == 0);
    CHECK(s.pairs.regime == t.pairs.regime);
    REQUIRE(t.pairs.forces.size() == s.pairs.forces.size());
    CHECK(std::memcmp(s.pairs.forces.data(), t.pairs.forces.data(), s.pairs.forces.size() * sizeof(dem::PairForces)) == 0);
    CHECK(t.walls.enabled == s.walls.enabled);
    CHECK(t.settings.normal_model == NormalModel::thornton_ning);
    CHECK(t.steps == 123456);
    CHECK(t.contact_evaluations == 99999999999L);
    CHECK(std::signbit(t.particles.position[0].x) == std::signbit(s.particles.position[0].x));
    CHECK(back.run.progress.phase == dem::RunPhase::unloading);
    CHECK(back.run.progress.result.warnings == c.run.progress.result.warnings);
    CHECK(back.inputs.scenario_text == c.inputs.scenario_text);
    CHECK(back.inputs.seed == 42);
    CHECK_FALSE(back.inputs.density_scaling);
    CHECK(back.inputs.packing->size() == 2);
    CHECK(back.curve.size() == 3);
    CHECK(back.curve[1].phase == "dwell");
    CHECK(back.snapshots[1].label == "D=0.700");
    CHECK(back.resumes == 3);
    CHECK(back.wall_seconds == 12.5);
}

TEST_CASE("a damaged, truncated, foreign or other-version checkpoint is refused with the reason", "[io][checkpoint]") {
    const std::string bytes = encode_checkpoint(sample_checkpoint());
    auto message = [](const std::string& b) { return test::input_error_message([&] { decode_checkpoint(b, "run/checkpoint.bin"); }); };
    SECTION("one flipped byte anywhere in the payload") {
        for (std::size_t at : {std::size_t{24}, bytes.size() / 2, bytes.size() - 1}) {
            std::string damaged = bytes;
            damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
            const std::string m = message(damaged);
            CHECK_THAT(m, Catch::StartsWith("run/checkpoint.bin: damaged checkpoint: CRC-32"));
        }
    }
    SECTION("cut short, as by a write that was killed") {
        CHECK_THAT(message(bytes.substr(0, bytes.size() - 100)), Catch::Contains("truncated checkpoint"));
        CHECK_THAT(message(bytes.substr(0, 10)), Catch::Contains("shorter than the 24-byte header"));
        CHECK_THAT(message(""), Catch::StartsWith("run/checkpoint.bin:"));
        CHECK_THAT(message(bytes + "x"), Catch::Contains("after the end of the payload"));
    }
    SECTION("another format version") {
        std::string future = bytes;
        future[8] = static_cast<char>(checkpoint_format_version + 1);
        CHECK_THAT(message(future), Catch::Contains(fmt::format("checkpoint format version {}; this granpress",
                                                                checkpoint_format_version + 1)));
        CHECK_THAT(message(future), Catch::Contains(fmt::format("reads version {} only", checkpoint_format_version)));
    }
    SECTION("not a checkpoint") {
        CHECK_THAT(message("[die]\ndiameter = \"4 mm\"\nparticle_count = 500\n"), Catch::Contains("not a granpress checkpoint"));
    }
    SECTION("a checksum that matches a state that does not hold together") {
        DemCheckpoint c = sample_checkpoint();
        c.run.simulation.pairs.second[0] = 99;  // past the 7 particles
        CHECK_THAT(message(encode_checkpoint(c)), Catch::Contains("section SIMU: pair 0 is not i < j < 7"));
        c = sample_checkpoint();
        std::swap(c.run.simulation.pairs.first[1], c.run.simulation.pairs.first[2]);  // (1, 2) before (0, 5)
        std::swap(c.run.simulation.pairs.second[1], c.run.simulation.pairs.second[2]);
        CHECK_THAT(message(encode_checkpoint(c)), Catch::Contains("pair 2 does not follow pair 1 in increasing (i, j) order"));
        c = sample_checkpoint();
        c.run.simulation.particles.mass.pop_back();
        CHECK_THAT(message(encode_checkpoint(c)), Catch::Contains("particle masses has 6 entries, expected 7"));
    }
}

TEST_CASE("a checkpoint file is written whole and read back, and a missing one is named", "[io][checkpoint]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("granpress-checkpoint-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / checkpoint_file_name).string();
    const DemCheckpoint c = sample_checkpoint();
    write_checkpoint(path, c);
    CHECK_FALSE(fs::exists(path + ".tmp"));
    CHECK(encode_checkpoint(read_checkpoint(path)) == encode_checkpoint(c));
    // A later one replaces it whole.
    DemCheckpoint later = c;
    later.resumes = 4;
    write_checkpoint(path, later);
    CHECK(read_checkpoint(path).resumes == 4);
    const std::string missing = (dir / "nothing.bin").string();
    CHECK_THAT(test::input_error_message([&] { read_checkpoint(missing); }), Catch::StartsWith(missing + ": cannot open"));
    fs::remove_all(dir);
}
