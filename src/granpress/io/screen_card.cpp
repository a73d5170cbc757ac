#include "granpress/io/screen_card.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/material_card.hpp"

namespace granpress::io {
namespace {

namespace fs = std::filesystem;

// One varied key and its values (numbers in SI or strings with units, as on a card).
struct Axis {
    std::string column;  // as in the table header: "young_modulus", "2.yield_pressure", "diameter"
    int component = 0;   // 0-based component the key belongs to
    std::string key;     // card key (dotted for sub-tables)
    std::vector<CardTable::Assignment> values;
    std::vector<std::string> labels;
};

// Keys that may be varied: the numeric keys of a material card, and `diameter` (a monodisperse
// bed of that size, replacing the card's distribution).
const std::vector<std::string> variable_keys{
    "young_modulus", "poisson_ratio", "yield_pressure", "true_density", "max_plastic_indentation_ratio",
    "intragranular_porosity", "sliding_friction", "rolling_friction", "wall_friction", "history_gap_ratio",
    "diameter"};

std::string relative_to(const std::string& card_path, const std::string& path) {
    if (fs::path(path).is_absolute()) return path;
    return (fs::path(card_path).parent_path() / path).lexically_normal().string();
}

Axis read_axis(const CardTable& vary, const std::string& column, std::size_t components) {
    Axis axis;
    axis.column = column;
    axis.key = column;
    // "2.yield_pressure" varies the second component of a mixture.
    if (column.size() > 2 && std::isdigit(static_cast<unsigned char>(column[0])) && column[1] == '.') {
        axis.component = column[0] - '1';
        axis.key = column.substr(2);
        if (axis.component < 0 || static_cast<std::size_t>(axis.component) >= components)
            vary.fail(column, fmt::format("component {} does not exist (the grid has {})", column[0], components));
    }
    if (std::find(variable_keys.begin(), variable_keys.end(), axis.key) == variable_keys.end()) {
        const std::string near = closest_match(axis.key, variable_keys);
        vary.fail(column, "cannot be varied" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                              "; allowed: young_modulus, poisson_ratio, yield_pressure, true_density, "
                              "max_plastic_indentation_ratio, intragranular_porosity, sliding_friction, "
                              "rolling_friction, wall_friction, history_gap_ratio, diameter");
    }
    const Dimension dimension = axis.key == "diameter" ? dim::length
                                : axis.key == "true_density" ? dim::density
                                : (axis.key == "young_modulus" || axis.key == "yield_pressure") ? dim::pressure
                                : dim::none;
    if (vary.is_table(column)) {
        const auto range = vary.subtable(column);
        // { from, to, steps }: evenly spaced, both ends included.
        const double from = range->quantity("from", dimension, Range{});
        const double to = range->quantity("to", dimension, Range{});
        const long steps = range->integer("steps", 1, static_cast<long>(max_screen_rows));
        range->finish();
        for (long i = 0; i < steps; ++i) {
            const double v = steps == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(steps - 1);
            axis.values.push_back({axis.key, v});
            axis.labels.push_back(fmt::format("{:.6g}", v));
        }
    } else {
        for (double v : vary.quantity_list(column, dimension, Range{})) {
            axis.values.push_back({axis.key, v});
            axis.labels.push_back(fmt::format("{:.6g}", v));
        }
    }
    if (axis.values.empty()) vary.fail(column, "needs at least one value");
    return axis;
}

// The card of one component with the row's values set, validated by the card reader.
Material varied_material(const CardTable& base, const std::vector<CardTable::Assignment>& values,
                         const std::string& grid_path) {
    std::vector<CardTable::Assignment> assignments;
    for (const auto& a : values) {
        if (a.path == "diameter") {
            assignments.push_back({"size.distribution", std::string("monodisperse")});
            assignments.push_back({"size.diameter", a.value});
            for (const char* drop : {"min_diameter", "max_diameter", "median_diameter", "geometric_std", "diameters",
                                     "volume_fractions"})
                assignments.push_back({std::string("size.") + drop, std::monostate{}});
            assignments.push_back({"provenance.size", "varied by screening grid " + grid_path});
        } else {
            assignments.push_back(a);
            assignments.push_back({"provenance." + a.path, "varied by screening grid " + grid_path});
        }
    }
    return read_material_card(base.with_values(assignments, base.file())).material;
}

}  // namespace

ScreenCard load_screen_card(const std::string& path) {
    const CardTable card = load_card(path);
    ScreenCard out;
    out.path = path;
    out.name = card.optional_string("name").value_or(path);

    // Components: one base card, or a [mixture] of cards.
    std::vector<CardTable> components;
    std::vector<std::vector<double>> fraction_rows;
    const auto mixture = card.subtable("mixture");
    if (mixture && card.has("base")) card.fail("base", "give either base or [mixture], not both");
    if (mixture) {
        for (const auto& component : mixture->string_list("components"))
            components.push_back(load_card(relative_to(path, component)));
        if (components.size() < 2) mixture->fail("components", "a mixture needs at least two material cards");
        if (auto series = mixture->subtable("series")) {
            // Binary series: mass fraction of the second component from `from` to `to`.
            if (components.size() != 2) series->fail("from", "a series is for binary mixtures; use fractions = [[...]]");
            const double from = series->number("from", Range::closed(0.0, 1.0));
            const double to = series->number("to", Range::closed(0.0, 1.0));
            const long steps = series->integer("steps", 2, 100000);
            series->finish();
            for (long i = 0; i < steps; ++i) {
                const double w = from + (to - from) * static_cast<double>(i) / static_cast<double>(steps - 1);
                fraction_rows.push_back({1.0 - w, w});
            }
        } else {
            for (const auto& row : mixture->number_lists("fractions", Range::closed(0.0, 1.0))) {
                if (row.size() != components.size())
                    mixture->fail("fractions", fmt::format("each row needs {} fractions (one per component)", components.size()));
                double total = 0.0;
                for (double w : row) total += w;
                if (std::abs(total - 1.0) > 1e-6)
                    mixture->fail("fractions", fmt::format("a row of mass fractions sums to {:g}, not 1", total));
                fraction_rows.push_back(row);
            }
            if (fraction_rows.empty()) mixture->fail("fractions", "missing: give fractions = [[...], ...] or series = {...}");
        }
        mixture->finish();
    } else {
        components.push_back(load_card(relative_to(path, card.string("base"))));
        fraction_rows.push_back({1.0});
    }
    // Component cards must be valid as they stand: a bad base card rejects the whole grid.
    for (const auto& c : components) (void)read_material_card(c);

    std::vector<Axis> axes;
    if (auto vary = card.subtable("vary")) {
        for (const std::string& column : vary->keys()) axes.push_back(read_axis(*vary, column, components.size()));
        vary->finish();
    }
    std::size_t total = fraction_rows.size();
    for (const auto& a : axes) {
        if (total > max_screen_rows / a.values.size())
            card.fail("vary", fmt::format("the grid has more than {} formulations; split it", max_screen_rows));
        total *= a.values.size();
    }

    if (auto targets = card.subtable("targets")) {
        if (targets->has("pressures"))
            out.target_pressures = targets->quantity_list("pressures", dim::pressure, Range::positive());
        if (targets->has("densities"))
            out.target_densities = targets->quantity_list("densities", dim::none, Range::open(0.0, 1.5));
        targets->finish();
    }
    if (out.target_pressures.empty() && out.target_densities.empty())
        card.fail("targets", "missing: give [targets] pressures = [...] and/or densities = [...]");

    // Die, protocol and [medium]: from a scenario card, or inline. Every other key was read
    // above, so the scenario reader's finish() also catches unknown keys of the grid card.
    if (card.has("scenario")) {
        out.scenario = load_scenario_card(relative_to(path, card.string("scenario")));
        card.finish();
    } else {
        out.scenario = read_scenario_card(card);
    }

    // Columns: the varied keys, then the mass fractions of a mixture.
    for (const auto& a : axes) out.input_columns.push_back(a.column);
    if (components.size() > 1)
        for (std::size_t c = 0; c < components.size(); ++c) out.input_columns.push_back(fmt::format("mass_fraction_{}", c + 1));

    out.rows.reserve(total);
    std::vector<std::size_t> index(axes.size(), 0);
    for (const auto& fractions : fraction_rows) {
        for (std::size_t n = 0; n < total / fraction_rows.size(); ++n) {
            // Odometer over the axes, last axis fastest.
            std::size_t rest = n;
            for (std::size_t a = axes.size(); a-- > 0;) {
                index[a] = rest % axes[a].values.size();
                rest /= axes[a].values.size();
            }
            ScreenRow row;
            for (std::size_t a = 0; a < axes.size(); ++a) row.inputs.push_back(axes[a].labels[index[a]]);
            if (components.size() > 1)
                for (double w : fractions) row.inputs.push_back(fmt::format("{:.6g}", w));
            try {
                Formulation f;
                for (std::size_t c = 0; c < components.size(); ++c) {
                    std::vector<CardTable::Assignment> values;
                    for (std::size_t a = 0; a < axes.size(); ++a)
                        if (static_cast<std::size_t>(axes[a].component) == c) values.push_back(axes[a].values[index[a]]);
                    const Material m = varied_material(components[c], values, path);
                    if (c == 0) f.name = m.name;
                    else f.name += " + " + m.name;
                    if (fractions[c] > 0.0) f.components.push_back({m, fractions[c]});
                }
                row.formulation = std::move(f);
            } catch (const InputError& e) {
                row.error = e.what();
            }
            out.rows.push_back(std::move(row));
        }
    }
    return out;
}

}  // namespace granpress::io
