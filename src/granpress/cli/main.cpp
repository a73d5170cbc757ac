// granpress: compaction of granule beds in a die. One file per subcommand (DESIGN 2); this one
// maps every failure to its exit code (DESIGN 3) so that nothing ends in an uncaught exception.
#include <cstdio>
#include <exception>
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/core/heap_reuse.hpp"
#include "granpress/core/memory_budget.hpp"

int main(int argc, char** argv) {
    using namespace granpress;
    CLI::App app{"granpress " GRANPRESS_VERSION
                 ": pressure–density curves of granule beds in a die (effective medium and DEM)"};
    app.require_subcommand(1);
    set_memory_budget(available_memory_bytes());
    reuse_freed_heap();
    app.set_version_flag("--version", GRANPRESS_VERSION);
    cli::commands::add_contact(app);
    cli::commands::add_curve(app);
    cli::commands::add_fit(app);
    cli::commands::add_screen(app);
    cli::commands::add_compare(app);
    cli::commands::add_collide(app);
    cli::commands::add_dem(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return exit_bad_input;
    } catch (const InputError& e) {
        fmt::print(stderr, "granpress: error: {}\n", e.what());
        return exit_bad_input;
    } catch (const NumericalError& e) {
        fmt::print(stderr, "granpress: numerical failure: {}\n", e.what());
        return exit_numerical;
    } catch (const Interrupted& e) {
        fmt::print(stderr, "granpress: interrupted: {}\n", e.what());
        return exit_interrupted;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "granpress: error: out of memory (reduce the problem size)\n");
        return exit_bad_input;
    } catch (const std::exception& e) {
        fmt::print(stderr, "granpress: internal error: {}\n", e.what());
        return 1;
    }
    return exit_ok;
}
