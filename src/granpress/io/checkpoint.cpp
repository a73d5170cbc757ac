#include "granpress/io/checkpoint.hpp"

#include <array>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/byte_codec.hpp"
#include "granpress/io/crc32.hpp"
#include "granpress/io/dem_run_codec.hpp"
#include "granpress/io/dem_state_codec.hpp"

namespace granpress::io {
namespace {

constexpr std::string_view magic{"\x89GPCK\r\n\x1a", 8};
constexpr std::size_t header_bytes = 8 + 4 + 8 + 4;
constexpr std::array<std::string_view, 7> section_tags{"META", "INPT", "SIMU", "PROG", "ROWS", "SNAP", "TIME"};

void put_inputs(ByteWriter& w, const DemRunInputs& in) {
    for (const std::string* s : {&in.material_path, &in.material_text, &in.scenario_path, &in.scenario_text,
                                 &in.packing_path})
        w.string(*s);
    w.boolean(in.packing.has_value());
    if (in.packing) put(w, *in.packing);
    w.boolean(in.seed.has_value());
    w.i64(in.seed.value_or(0));
    w.boolean(in.density_scaling.has_value());
    w.f64(in.density_scaling.value_or(0.0));
    w.boolean(in.time_step_factor.has_value());
    w.f64(in.time_step_factor.value_or(0.0));
    w.string(in.model);
    w.i64(in.threads);
    w.f64(in.checkpoint_every);
}

void get_inputs(ByteReader& r, DemRunInputs& in) {
    for (std::string* s : {&in.material_path, &in.material_text, &in.scenario_path, &in.scenario_text,
                           &in.packing_path})
        *s = r.string();
    if (r.boolean()) get(r, in.packing.emplace());
    const bool has_seed = r.boolean();
    const long seed = r.i64();
    if (has_seed) in.seed = seed;
    const bool has_scaling = r.boolean();
    const double scaling = r.f64();
    if (has_scaling) in.density_scaling = scaling;
    const bool has_factor = r.boolean();
    const double factor = r.f64();
    if (has_factor) in.time_step_factor = factor;
    in.model = r.string();
    const long threads = r.i64();
    if (threads < 1 || threads > 1024) r.fail(fmt::format("thread count {} is outside 1..1024", threads));
    in.threads = static_cast<int>(threads);
    in.checkpoint_every = r.f64();
}

void put_snapshots(ByteWriter& w, const std::vector<SnapshotEntry>& log) {
    w.count(log.size());
    for (const SnapshotEntry& e : log) {
        w.i64(e.index);
        w.string(e.label);
        w.f64(e.time);
        w.f64(e.relative_density);
        w.f64(e.upper_punch_pressure);
    }
}

void get_snapshots(ByteReader& r, std::vector<SnapshotEntry>& log) {
    const std::size_t n = r.count(8 + 8 + 3 * 8);
    log.resize(n);
    for (SnapshotEntry& e : log) {
        e.index = r.i64();
        e.label = r.string();
        e.time = r.f64();
        e.relative_density = r.f64();
        e.upper_punch_pressure = r.f64();
    }
}

}  // namespace

std::string encode_checkpoint(const DemCheckpoint& c) {
    std::array<ByteWriter, section_tags.size()> s;
    s[0].string(c.granpress_version);
    put_inputs(s[1], c.inputs);
    put(s[2], c.run.simulation);
    put(s[3], c.run.progress);
    put(s[4], c.curve);
    put_snapshots(s[5], c.snapshots);
    s[6].f64(c.wall_seconds);
    s[6].i64(c.resumes);
    ByteWriter payload;
    for (std::size_t k = 0; k < s.size(); ++k) {
        payload.raw(section_tags[k]);
        payload.u64(s[k].bytes().size());
        payload.raw(s[k].bytes());
    }
    ByteWriter file;
    file.raw(magic);
    file.u32(checkpoint_format_version);
    file.u64(payload.bytes().size());
    file.u32(crc32(payload.bytes()));
    file.raw(payload.bytes());
    return file.take();
}

DemCheckpoint decode_checkpoint(std::string_view bytes, const std::string& name) {
    auto fail = [&](const std::string& reason) -> void { throw InputError(fmt::format("{}: {}", name, reason)); };
    if (bytes.size() < header_bytes)
        fail(fmt::format("not a usable checkpoint: {} bytes, shorter than the {}-byte header (truncated?)", bytes.size(),
                         header_bytes));
    if (bytes.substr(0, magic.size()) != magic) fail("not a granpress checkpoint (its first bytes are not the checkpoint magic)");
    ByteReader header(bytes.substr(magic.size(), header_bytes - magic.size()), name);
    const std::uint32_t version = header.u32();
    if (version != checkpoint_format_version)
        fail(fmt::format("checkpoint format version {}; this granpress ({}) reads version {} only", version,
                         GRANPRESS_VERSION, checkpoint_format_version));
    const std::uint64_t length = header.u64();
    const std::uint32_t stored_crc = header.u32();
    const std::size_t available = bytes.size() - header_bytes;
    if (length > available)
        fail(fmt::format("truncated checkpoint: the header announces {} payload bytes, the file holds {}", length,
                         available));
    if (length < available)
        fail(fmt::format("damaged checkpoint: {} bytes after the end of the payload", available - length));
    const std::string_view payload = bytes.substr(header_bytes);
    const std::uint32_t crc = crc32(payload);
    if (crc != stored_crc)
        fail(fmt::format("damaged checkpoint: CRC-32 of the payload is {:08x}, the header says {:08x}", crc, stored_crc));

    DemCheckpoint c;
    ByteReader sections(payload, name);
    for (std::string_view tag : section_tags) {
        const std::string_view found = sections.raw(4);
        if (found != tag) sections.fail(fmt::format("section \"{}\" where \"{}\" was expected", found, tag));
        const std::size_t size = sections.count(1);
        ByteReader r(sections.raw(size), fmt::format("{}: section {}", name, tag));
        if (tag == "META") c.granpress_version = r.string();
        else if (tag == "INPT") get_inputs(r, c.inputs);
        else if (tag == "SIMU") get(r, c.run.simulation);
        else if (tag == "PROG") get(r, c.run.progress);
        else if (tag == "ROWS") get(r, c.curve);
        else if (tag == "SNAP") get_snapshots(r, c.snapshots);
        else if (tag == "TIME") {
            c.wall_seconds = r.f64();
            c.resumes = r.i64();
        }
        if (!r.at_end()) r.fail(fmt::format("{} bytes left over", r.remaining()));
    }
    if (!sections.at_end()) sections.fail("bytes after the last section");
    if (c.run.progress.reference.position.size() != c.run.simulation.particles.size() &&
        c.run.progress.phase != dem::RunPhase::filling)
        fail("the reference bed and the particles differ in number");
    return c;
}

void write_checkpoint(const std::string& path, const DemCheckpoint& checkpoint) {
    write_file_durably(path, encode_checkpoint(checkpoint));
}

DemCheckpoint read_checkpoint(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the checkpoint (no such file or not readable)", path));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) throw InputError(fmt::format("{}: cannot read the checkpoint (read error)", path));
    return decode_checkpoint(bytes.str(), path);
}

}  // namespace granpress::io
