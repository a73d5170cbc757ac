#include "granpress/io/scenario_card.hpp"

#include <fmt/format.h>

namespace granpress::io {

ScenarioCard read_scenario_card(const CardTable& card) {
    ScenarioCard out;
    out.path = card.file();
    out.name = card.optional_string("name").value_or(card.file());
    if (auto die = card.subtable("die")) {
        out.die.diameter = die->quantity("diameter", dim::length, Range::left_open(0.0, 1.0));
        out.fill.particle_count = die->optional_integer("particle_count", 1, 100'000'000);
        out.fill.fill_height = die->optional_quantity("fill_height", dim::length, Range::left_open(0.0, 10.0));
        if (out.fill.particle_count && out.fill.fill_height)
            die->fail("fill_height", "give particle_count or fill_height, not both");
        die->finish();
    } else {
        card.fail("die", "missing table [die] (diameter, and particle_count or fill_height)");
    }
    if (auto protocol = card.subtable("protocol")) {
        Protocol& p = out.protocol;
        p.target_pressure = protocol->optional_quantity("target_pressure", dim::pressure, Range::left_open(0.0, 1e11));
        p.target_density = protocol->optional_number("target_density", Range::open(0.0, 2.0));
        if (p.target_pressure && p.target_density)
            protocol->fail("target_density", "give target_pressure or target_density, not both");
        if (!p.target_pressure && !p.target_density)
            protocol->fail("target_pressure", "missing: give target_pressure (e.g. \"200 MPa\") or target_density");
        p.punch_speed = protocol->optional_quantity("punch_speed", dim::speed, Range::left_open(0.0, 100.0)).value_or(0.0);
        p.unload = protocol->optional_boolean("unload").value_or(true);
        p.reload = protocol->optional_boolean("reload").value_or(false);
        p.dwell = protocol->optional_quantity("dwell", dim::time, Range::non_negative()).value_or(0.0);
        protocol->finish();
    } else {
        card.fail("protocol", "missing table [protocol] (target_pressure or target_density, unload)");
    }
    out.dem = card.subtable("dem");
    out.medium = card.subtable("medium");
    card.finish();
    return out;
}

ScenarioCard load_scenario_card(const std::string& path) { return read_scenario_card(load_card(path)); }

}  // namespace granpress::io
