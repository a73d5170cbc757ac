#include "granpress/io/material_card.hpp"

#include <cmath>
#include <string>
#include <vector>
#include <fmt/format.h>

#include "granpress/contact/normal.hpp"
#include "granpress/contact/pair.hpp"
#include "granpress/core/error.hpp"

namespace granpress::io {
namespace {

SizeDistribution read_size(const CardTable& size) {
    SizeDistribution s;
    const std::string shape =
        size.string("distribution", {"monodisperse", "uniform-by-volume", "log-normal", "discrete"});
    const Range diameter_range = Range::left_open(0.0, 0.1);  // up to 10 cm: granules, not boulders
    if (shape == "monodisperse") {
        s.shape = SizeShape::monodisperse;
        s.diameter = size.quantity("diameter", dim::length, diameter_range);
    } else if (shape == "discrete") {
        s.shape = SizeShape::discrete;
        const auto diameters = size.quantity_list("diameters", dim::length, diameter_range);
        const auto fractions = size.quantity_list("volume_fractions", dim::none, Range::left_open(0.0, 1.0));
        if (diameters.size() != fractions.size())
            size.fail("volume_fractions", fmt::format("needs one entry per diameter ({} diameters, {} fractions)",
                                                      diameters.size(), fractions.size()));
        double total = 0.0;
        for (double f : fractions) total += f;
        if (std::abs(total - 1.0) > 1e-6)
            size.fail("volume_fractions", fmt::format("must sum to 1 (they sum to {:g})", total));
        for (std::size_t i = 0; i < diameters.size(); ++i) s.classes.push_back({diameters[i], fractions[i]});
    } else {
        s.shape = shape == "log-normal" ? SizeShape::log_normal : SizeShape::uniform_by_volume;
        s.min_diameter = size.quantity("min_diameter", dim::length, diameter_range);
        s.max_diameter = size.quantity("max_diameter", dim::length, diameter_range);
        if (s.max_diameter <= s.min_diameter)
            size.fail("max_diameter", fmt::format("must exceed min_diameter ({:g} m)", s.min_diameter));
        if (s.shape == SizeShape::log_normal) {
            s.median_diameter = size.quantity("median_diameter", dim::length, diameter_range);
            s.geometric_std = size.number("geometric_std", Range::left_open(1.0, 10.0));
            if (s.median_diameter < s.min_diameter / 3.0 || s.median_diameter > 3.0 * s.max_diameter)
                size.fail("median_diameter", "must lie within a factor 3 of the sieve limits (else the "
                                             "truncated distribution has almost no mass)");
        }
    }
    size.finish();
    return s;
}

}  // namespace

void check_cap_against_yield(const Material& m, const std::string& where, double die_diameter,
                             const std::string& key) {
    if (m.yield_pressure <= 0.0) return;
    auto check = [&](const contact::PairProperties& pair, const std::string& what) {
        const auto law = contact::make_normal_law(pair, NormalModel::thornton_ning);
        if (pair.max_plastic_overlap < law.yield_overlap * (1.0 - 1e-12))
            throw InputError(fmt::format(
                "{}: key '{}': κe = {:g} gives δe = {:.4g} m below the yield overlap "
                "δy = {:.4g} m for {}; κe must be at least {:.4g} (δe = δy is plain Hertz)",
                where, key, m.max_plastic_indentation_ratio, pair.max_plastic_overlap, law.yield_overlap, what,
                m.max_plastic_indentation_ratio * law.yield_overlap / pair.max_plastic_overlap));
    };
    const double small = 0.5 * m.size.smallest(), large = 0.5 * m.size.largest();
    check(contact::particle_pair(m, small, m, small), fmt::format("particle–particle contacts (R = {:g} m)", small));
    check(contact::particle_pair(m, small, m, large), "particle–particle contacts of the smallest and largest sizes");
    check(contact::particle_pair(m, large, m, large), fmt::format("particle–particle contacts (R = {:g} m)", large));
    check(contact::particle_flat_wall(m, small), "particle–punch contacts");
    check(contact::particle_flat_wall(m, large), "particle–punch contacts");
    if (die_diameter > 0.0 && die_diameter <= 2.0 * large)
        throw InputError(fmt::format("{}: the die diameter {:g} m is not larger than the largest granule ({:g} m): "
                                     "the granules do not fit in the die",
                                     where, die_diameter, 2.0 * large));
    if (die_diameter > 0.0) {
        check(contact::particle_die_wall(m, small, 0.5 * die_diameter), "particle–die-wall contacts");
        check(contact::particle_die_wall(m, large, 0.5 * die_diameter), "particle–die-wall contacts");
    }
}

MaterialCard read_material_card(const CardTable& card) {
    MaterialCard out;
    out.path = card.file();
    Material& m = out.material;
    m.name = card.string("name");
    m.young_modulus = card.quantity("young_modulus", dim::pressure, Range::left_open(0.0, 1e13));
    m.poisson_ratio = card.number("poisson_ratio", Range::open(-1.0, 0.5));
    m.yield_pressure = card.quantity("yield_pressure", dim::pressure, Range::left_open(0.0, 1e12));
    if (m.yield_pressure >= m.young_modulus)
        card.fail("yield_pressure", fmt::format("must be below young_modulus ({:g} Pa)", m.young_modulus));
    m.true_density = card.quantity("true_density", dim::density, Range::left_open(0.0, 3e4));
    m.sliding_friction = card.number("sliding_friction", Range::closed(0.0, 10.0));
    m.rolling_friction = card.number("rolling_friction", Range::closed(0.0, 10.0));
    m.wall_friction = card.number("wall_friction", Range::closed(0.0, 10.0));
    m.history_gap_ratio =
        card.optional_number("history_gap_ratio", Range::closed(0.0, 1.0)).value_or(m.history_gap_ratio);
    m.rolling = card.optional_string("rolling", {"spring-limited", "constant-torque"}).value_or("spring-limited") ==
                        "constant-torque"
                    ? RollingModel::constant_torque
                    : RollingModel::spring_limited;
    m.delta_e_rule =
        card.optional_string("delta_e_rule", {"per-particle", "effective-radius"}).value_or("per-particle") ==
                "effective-radius"
            ? DeltaERule::effective_radius
            : DeltaERule::per_particle;

    // κe given directly, or derived from pore exhaustion of the intragranular porosity φg at
    // Z contacts: κe ≈ √(4φg/(3Z)) (DESIGN 1.3).
    const bool direct = card.has("max_plastic_indentation_ratio");
    const bool porous = card.has("intragranular_porosity");
    if (direct == porous)
        card.fail("max_plastic_indentation_ratio",
                  "give exactly one of max_plastic_indentation_ratio (κe, in (0, 1]) or intragranular_porosity (φg)");
    if (direct) {
        m.max_plastic_indentation_ratio = card.number("max_plastic_indentation_ratio", Range::left_open(0.0, 1.0));
    } else {
        const double porosity = card.number("intragranular_porosity", Range::open(0.0, 1.0));
        const double contacts = card.optional_number("pore_exhaustion_coordination", Range::closed(1.0, 20.0)).value_or(8.0);
        m.max_plastic_indentation_ratio = std::sqrt(4.0 * porosity / (3.0 * contacts));
    }

    const auto size = card.subtable("size");
    if (!size) card.fail("size", "missing table [size] (distribution = \"monodisperse\" with diameter, or sieve limits)");
    m.size = read_size(*size);

    // Every value carries its provenance: a source, or "assumed".
    const auto provenance = card.subtable("provenance");
    if (!provenance) card.fail("provenance", "missing table [provenance]: say where each value comes from, or \"assumed\"");
    for (const std::string& key : provenance->keys()) {
        const std::string note = provenance->string(key);
        if (note.find_first_not_of(" \t") == std::string::npos)
            provenance->fail(key, "empty provenance: give a source or \"assumed\"");
        out.provenance[key] = note;
    }
    // A provenance entry for a key the card does not set is usually a typo: report it first, at
    // its own line, rather than the entry it was meant to be.
    const std::vector<std::string> card_keys = card.keys();
    for (const auto& [key, note] : out.provenance) {
        if (card.has(key)) continue;
        const std::string near = closest_match(key, card_keys);
        provenance->fail(key, "provenance for a key the card does not set" +
                                  (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
    }
    auto require = [&](const char* key) {
        if (!out.provenance.count(key)) provenance->fail(key, "missing: every value needs its source or \"assumed\"");
    };
    for (const char* key : {"young_modulus", "poisson_ratio", "yield_pressure", "true_density", "sliding_friction",
                            "rolling_friction", "wall_friction", "size"})
        require(key);
    const char* cap_key = direct ? "max_plastic_indentation_ratio" : "intragranular_porosity";
    require(cap_key);
    // Optional values, once set, need their provenance like the required ones.
    if (card.has("history_gap_ratio")) require("history_gap_ratio");
    if (!direct && card.has("pore_exhaustion_coordination")) require("pore_exhaustion_coordination");

    card.finish();
    check_cap_against_yield(m, card.where(cap_key), 0.0, cap_key);
    return out;
}

MaterialCard load_material_card(const std::string& path) { return read_material_card(load_card(path)); }

}  // namespace granpress::io
