#include "granpress/io/medium_card.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/csv.hpp"

namespace granpress::io {

void read_neighbour_table(const std::string& path, medium::ClosureSettings& closure) {
    const CsvData data = read_csv(path);
    if (data.column("distance_ratio") < 0 || data.column("neighbour_count") < 0)
        throw InputError(fmt::format("{}: a neighbour-shell table needs columns distance_ratio (r/2R) and "
                                     "neighbour_count (N(r))", path));
    closure.table_distance_ratio = data.numbers("distance_ratio");
    closure.table_count = data.numbers("neighbour_count");
}

void read_closure_file(const std::string& path, medium::MediumSettings& settings) {
    const CardTable closure = load_card(path);
    const auto medium = closure.subtable("medium");
    if (!medium) closure.fail("medium", "missing table [medium] (a closure file holds [medium] keys)");
    read_medium_card(*medium, settings);
    closure.finish();
}

void read_medium_card(const CardTable& medium, medium::MediumSettings& settings) {
    using medium::ClosureKind;
    settings.initial_density =
        medium.optional_number("initial_density", Range::open(0.0, 1.0)).value_or(settings.initial_density);
    if (auto closure = medium.optional_string("closure", {"linear", "neighbour-shell"}))
        settings.closure.kind = *closure == "linear" ? ClosureKind::linear : ClosureKind::neighbour_shell;
    auto& c = settings.closure;
    c.initial_coordination =
        medium.optional_number("initial_coordination", Range::left_open(0.0, 14.0)).value_or(c.initial_coordination);
    c.coordination_slope =
        medium.optional_number("coordination_slope", Range::closed(0.0, 100.0)).value_or(c.coordination_slope);
    c.birth_density_limit =
        medium.optional_number("birth_density_limit", Range::left_open(0.0, 1.5)).value_or(c.birth_density_limit);
    c.shell_amplitude =
        medium.optional_number("neighbour_shell_amplitude", Range::left_open(0.0, 1000.0)).value_or(c.shell_amplitude);
    c.shell_exponent =
        medium.optional_number("neighbour_shell_exponent", Range::left_open(0.0, 4.0)).value_or(c.shell_exponent);
    c.shell_max_gap =
        medium.optional_number("neighbour_shell_max_gap", Range::left_open(0.0, 1.0)).value_or(c.shell_max_gap);
    if (auto table = medium.optional_string("neighbour_shell_table")) {
        std::filesystem::path path(*table);
        if (path.is_relative()) path = std::filesystem::path(medium.file()).parent_path() / path;
        try {
            read_neighbour_table(path.string(), c);
        } catch (const InputError& e) {
            medium.fail("neighbour_shell_table", e.what());
        }
    }
    if (c.kind == ClosureKind::neighbour_shell && c.table_count.empty() && !(c.shell_amplitude > 0.0))
        medium.fail("closure", "\"neighbour-shell\" needs neighbour_shell_amplitude (A) or neighbour_shell_table");
    settings.orientation_nodes = static_cast<int>(
        medium.optional_integer("orientation_nodes", 2, 1024).value_or(settings.orientation_nodes));
    settings.gap_nodes = static_cast<int>(medium.optional_integer("gap_nodes", 1, 1024).value_or(settings.gap_nodes));
    settings.size_classes =
        static_cast<int>(medium.optional_integer("size_classes", 1, 64).value_or(settings.size_classes));
    medium.finish();
}

}  // namespace granpress::io
