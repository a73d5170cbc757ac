#pragma once
// Runs the built `granpress` (GRANPRESS_BINARY) as a user would, in a scratch directory of its own.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace granpress::test {

namespace fs = std::filesystem;

// The default material card, as the flag the commands take.
inline const std::string material = "--material models/materials/mcc-granules.toml";

struct Run {
    int exit_code = -1;
    bool exited = false;  // false: killed by a signal (a crash)
    std::string out, err;
};

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// A scratch directory of its own per test case, removed at the end.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name)
        : dir(fs::temp_directory_path() / ("granpress_cli_" + std::to_string(::getpid()) + "_" + name)) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    fs::path write(const std::string& file, const std::string& text) const {
        std::ofstream(dir / file, std::ios::binary) << text;
        return dir / file;
    }
};

inline Run run_granpress(const std::string& args, const Scratch& scratch) {
    const fs::path out = scratch.dir / "stdout.txt", err = scratch.dir / "stderr.txt";
    const std::string command =
        quoted(GRANPRESS_BINARY) + " " + args + " >" + quoted(out.string()) + " 2>" + quoted(err.string());
    const int status = std::system(command.c_str());
    Run r;
    r.exited = WIFEXITED(status);
    r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

}  // namespace granpress::test
