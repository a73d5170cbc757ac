#include "granpress/io/dem_card.hpp"

#include <fmt/format.h>

#include "granpress/contact/contact_law.hpp"

namespace granpress::io {

dem::RunSettings read_dem_section(const std::optional<CardTable>& section) {
    dem::RunSettings s;
    if (!section) return s;
    const CardTable& t = *section;
    if (auto seed = t.optional_integer("seed", 0, 4'000'000'000'000'000'000L)) s.seed = static_cast<std::uint64_t>(*seed);
    s.time_step_factor = t.optional_number("time_step_factor", Range::left_open(0.0, 1.0)).value_or(s.time_step_factor);
    s.density_scaling = t.optional_number("density_scaling", Range::closed(1.0, 1e12)).value_or(s.density_scaling);
    s.damping_ratio = t.optional_number("damping_ratio", Range::closed(0.0, 1.0)).value_or(s.damping_ratio);
    s.skin_ratio = t.optional_number("skin_ratio", Range::left_open(0.0, 1.0)).value_or(s.skin_ratio);
    constexpr Dimension acceleration{1, 0, -2};
    s.gravity = t.optional_quantity("gravity", acceleration, Range::closed(0.0, 1e4)).value_or(s.gravity);
    if (auto model = t.optional_string("normal_model", {"hertz", "thornton-ning", "thornton-ning-capped"}))
        s.normal_model = *contact::normal_model_from_name(*model);
    if (auto n = t.optional_integer("curve_samples", 10, 1'000'000)) s.curve_samples = static_cast<int>(*n);
    if (t.has("snapshot_densities")) s.snapshot_densities = t.quantity_list("snapshot_densities", dim::none, Range::open(0.0, 2.0));
    s.fill.insertion_fraction = t.optional_number("fill_insertion_fraction", Range::left_open(0.0, 0.4)).value_or(s.fill.insertion_fraction);
    s.fill.damping_ratio = t.optional_number("fill_damping_ratio", Range::closed(0.0, 1.0)).value_or(s.fill.damping_ratio);
    s.fill.kinetic_ratio = t.optional_number("fill_kinetic_ratio", Range::open(0.0, 1.0)).value_or(s.fill.kinetic_ratio);
    s.fill.time_step_factor = t.optional_number("fill_time_step_factor", Range::left_open(0.0, 1.0)).value_or(s.fill.time_step_factor);
    s.fill.max_time = t.optional_quantity("fill_max_time", dim::time, Range::left_open(0.0, 1e3)).value_or(s.fill.max_time);
    t.finish();
    return s;
}

}  // namespace granpress::io
