// `granpress dem --checkpoint-every` killed at any moment and `--resume`d (issue 7, long runs):
// SIGKILL while filling, SIGKILL while compacting, SIGTERM, then a resume to the end gives the
// uninterrupted run's files byte for byte; resuming what cannot be resumed exits 2 and says why.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "granpress/core/error.hpp"
#include "granpress/io/checkpoint.hpp"
#include "run_granpress.hpp"
#include "spawn_granpress.hpp"

using namespace granpress;
using namespace granpress::test;

namespace {

const std::vector<std::string> tiny_run{"dem", "--material", "models/materials/mcc-granules.toml", "--scenario",
                                        "tests/data/die-tiny.toml", "--threads", "2"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// The run's checkpoint if there is one. Renamed into place whole, it always reads: a damaged one
// here is a failure of the atomic write, not a race.
std::optional<io::DemCheckpoint> current_checkpoint(const fs::path& dir) {
    const fs::path path = dir / io::checkpoint_file_name;
    std::error_code ec;
    if (!fs::exists(path, ec)) return std::nullopt;
    try {
        return io::read_checkpoint(path.string());
    } catch (const InputError& e) {
        if (std::string(e.what()).find("cannot open") != std::string::npos) return std::nullopt;  // removed at the end
        FAIL("a checkpoint that does not read: " << e.what());
    }
    return std::nullopt;
}

}  // namespace

TEST_CASE("granpress dem killed mid-run and resumed writes the uninterrupted run's curve.csv byte for byte",
          "[cli][dem][checkpoint]") {
    Scratch scratch("dem_resume");
    const fs::path ref = scratch.dir / "ref", run = scratch.dir / "run";
    Background reference(with(tiny_run, {"--out-dir", ref.string()}), scratch.dir / "ref.log");
    const std::vector<std::string> resume{"dem", "--resume", run.string()};
    // A checkpoint written by the piece that was resumed `resumes` times, past the fill if asked.
    auto checkpoint_of = [&](long resumes, bool past_fill) {
        const auto c = current_checkpoint(run);
        return c && c->resumes == resumes && (!past_fill || c->run.progress.phase != dem::RunPhase::filling);
    };

    // 1. SIGKILL at the first checkpoint, 0.2 s in: while filling.
    {
        Background piece(with(tiny_run, {"--out-dir", run.string(), "--checkpoint-every", "0.2 s"}), scratch.dir / "1.log");
        REQUIRE(wait_until([&] { return checkpoint_of(0, false) || piece.finished(); }, 120));
        REQUIRE_FALSE(piece.finished());
        piece.signal(SIGKILL);
        CHECK(piece.wait() == -SIGKILL);
    }
    fs::copy_file(run / io::checkpoint_file_name, scratch.dir / "first.bin");
    // What a kill in the middle of writing a checkpoint leaves: a temporary beside the whole one.
    scratch.write("run/checkpoint.bin.tmp", "half a checkpoint");
    CHECK_FALSE(fs::exists(run / "curve.csv"));

    // 2. SIGKILL once the resumed piece has checkpointed past the fill; 3. SIGTERM in the next piece.
    bool ended_early = false;
    {
        Background piece(resume, scratch.dir / "2.log");
        REQUIRE(wait_until([&] { return checkpoint_of(1, true) || piece.finished(); }, 120));
        ended_early = piece.finished();
        piece.signal(SIGKILL);
        piece.wait();
    }
    if (!ended_early) {
        Background piece(resume, scratch.dir / "3.log");
        REQUIRE(wait_until([&] { return checkpoint_of(2, false) || piece.finished(); }, 120));
        ended_early = piece.finished();
        piece.signal(SIGTERM);
        if (!ended_early) {
            CHECK(piece.wait() == 130);
            CHECK(fs::exists(run / "curve.csv.partial"));
            CHECK_THAT(slurp(scratch.dir / "3.log"), Catch::Contains("checkpoint written"));
            CHECK(current_checkpoint(run)->resumes == 2);  // the one written on the signal
        }
    }
    if (ended_early) WARN("a piece ran to the end before it could be killed: fewer interruptions were tested");

    // 4. To the end.
    Run last = run_granpress("dem --resume " + quoted(run.string()), scratch);
    INFO(last.err);
    REQUIRE(last.exit_code == 0);
    REQUIRE(reference.wait() == 0);
    CHECK(slurp(run / "curve.csv") == slurp(ref / "curve.csv"));
    // ... and every other file but the summary (timings) the same bytes too.
    for (const auto& entry : fs::directory_iterator(ref)) {
        const std::string name = entry.path().filename().string();
        if (name == "summary.json") continue;
        INFO(name);
        CHECK(slurp(run / name) == slurp(entry.path()));
    }
    const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
    const auto uninterrupted = nlohmann::json::parse(slurp(ref / "summary.json"));
    CHECK(summary["timing"]["resumes"].get<long>() == (ended_early ? 1 : 3));
    CHECK(summary["timing"]["wall_seconds"].get<double>() > summary["timing"]["last_piece_seconds"].get<double>());
    CHECK(uninterrupted["timing"]["resumes"].get<long>() == 0);
    CHECK(summary["peak_pressure_Pa"] == uninterrupted["peak_pressure_Pa"]);
    CHECK(summary["timing"]["compaction_steps"] == uninterrupted["timing"]["compaction_steps"]);
    CHECK_FALSE(fs::exists(run / io::checkpoint_file_name));  // removed once complete
    CHECK_FALSE(fs::exists(run / "checkpoint.bin.tmp"));

    // Nothing left to resume: exit 2 and why.
    Run again = run_granpress("dem --resume " + quoted(run.string()), scratch);
    CHECK(again.exit_code == 2);
    CHECK_THAT(again.err, Catch::Contains("is complete"));
    fs::create_directories(scratch.dir / "empty");
    Run empty = run_granpress("dem --resume " + quoted((scratch.dir / "empty").string()), scratch);
    CHECK(empty.exit_code == 2);
    CHECK_THAT(empty.err, Catch::Contains("empty/checkpoint.bin: no checkpoint"));
    // A damaged checkpoint: exit 2 naming the file and the reason.
    std::string bytes = slurp(scratch.dir / "first.bin");
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x01);
    fs::create_directories(scratch.dir / "damaged");
    std::ofstream(scratch.dir / "damaged" / "checkpoint.bin", std::ios::binary) << bytes;
    Run damaged = run_granpress("dem --resume " + quoted((scratch.dir / "damaged").string()), scratch);
    CHECK(damaged.exit_code == 2);
    CHECK_THAT(damaged.err, Catch::Contains("damaged/checkpoint.bin: damaged checkpoint: CRC-32"));
}

TEST_CASE("granpress dem --resume and --checkpoint-every refuse what they cannot use", "[cli][dem][checkpoint]") {
    Scratch scratch("dem_resume_flags");
    Run r = run_granpress("dem --resume " + quoted(scratch.dir.string()) + " --seed 4", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("option --seed: --resume DIR takes the run's inputs from its checkpoint"));
    r = run_granpress("dem --resume " + quoted((scratch.dir / "nowhere").string()), scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("no such run directory"));
    r = run_granpress("dem --scenario tests/data/die-tiny.toml --out-dir " + quoted(scratch.dir.string()), scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("option --material is required (or --resume DIR)"));
    const std::string cards = "dem --material models/materials/mcc-granules.toml --scenario tests/data/die-tiny.toml "
                              "--out-dir " + quoted((scratch.dir / "out").string());
    r = run_granpress(cards + " --checkpoint-every '5 MPa'", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("option --checkpoint-every"));
    r = run_granpress(cards + " --checkpoint-every 0", scratch);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("not a positive time"));
}

TEST_CASE("granpress dem without checkpoints: SIGINT keeps the curve as curve.csv.partial and exits 130",
          "[cli][dem][checkpoint]") {
    Scratch scratch("dem_sigint");
    const fs::path out = scratch.dir / "out";
    Background piece(with(tiny_run, {"--out-dir", out.string()}), scratch.dir / "log");
    // The fill's snapshot is written when compaction starts.
    REQUIRE(wait_until([&] { return fs::exists(out / "particles_0000.vtu") || piece.finished(); }, 120));
    REQUIRE_FALSE(piece.finished());
    piece.signal(SIGINT);
    CHECK(piece.wait() == 130);
    CHECK_THAT(slurp(scratch.dir / "log"), Catch::Contains("partial curve kept as curve.csv.partial"));
    CHECK(fs::exists(out / "curve.csv.partial"));
    CHECK_FALSE(fs::exists(out / "curve.csv"));
    CHECK_FALSE(fs::exists(out / io::checkpoint_file_name));
}
