// granpress contact: one granule pair's force–overlap path (DESIGN 3).
#include <fmt/format.h>

#include "granpress/cli/common.hpp"
#include "granpress/contact/contact_law.hpp"
#include "granpress/contact/overlap_path.hpp"
#include "granpress/core/error.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/plot.hpp"

namespace granpress::cli::commands {
namespace {

struct ContactOptions {
    std::string material, against = "particle", radius, path = "0, 8 um, 3 um, 12 um, 0";
    std::string model = "thornton-ning-capped", out, plot;
    int steps = 200;
};

std::vector<double> parse_waypoints(const std::string& text) {
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const double overlap = quantity_flag("--path", item, dim::length);
        if (overlap < 0.0) throw InputError(fmt::format("option --path: overlap \"{}\" is negative", item));
        out.push_back(overlap);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() < 2) throw InputError("option --path: give at least two overlap waypoints, e.g. \"0, 8 um, 0\"");
    return out;
}

void run(const ContactOptions& o) {
    // Flag combinations first, before any output is written.
    if (!o.plot.empty() && o.out.empty()) throw InputError("option --plot needs --out (the plot reads the CSV)");
    const io::MaterialCard card = io::load_material_card(o.material);
    const Material& m = card.material;
    const double radius = o.radius.empty() ? representative_radius(m) : quantity_flag("--radius", o.radius, dim::length);
    if (!(radius > 0.0)) throw InputError("option --radius: must be positive");
    Material single = m;
    single.size = SizeDistribution{};
    single.size.diameter = 2.0 * radius;
    io::check_cap_against_yield(single, o.material);
    const auto pair = o.against == "wall" ? contact::particle_flat_wall(m, radius) : contact::particle_pair(m, radius, m, radius);
    const NormalModel model = normal_model_flag(o.model);
    const auto law = contact::make_normal_law(pair, model);
    const auto waypoints = parse_waypoints(o.path);
    for (double w : waypoints)
        if (w >= radius)
            throw InputError(fmt::format("option --path: overlap {:g} m is not below the particle radius {:g} m", w, radius));
    const auto samples = contact::walk_overlap_path(law, waypoints, o.steps);

    io::CsvTable table{{"overlap_m", "force_N", "stiffness_N_per_m", "regime"}, {}};
    for (const auto& s : samples)
        table.add_row({s.overlap, s.state.force, s.state.stiffness, std::string(contact::regime_name(s.state.regime))});
    io::write_csv(o.out.empty() ? "-" : o.out, table);

    if (!o.out.empty()) {  // a short table on the terminal; the CSV holds every step
        fmt::print("granpress contact: {} ({}), {} contact, R = {:.1f} um, law {}\n", m.name, o.material, o.against,
                   radius * 1e6, o.model);
        fmt::print("  yield overlap {:.4g} um, max plastic overlap {:.4g} um, yield force {:.4g} mN\n",
                   law.yield_overlap * 1e6, law.max_plastic_overlap * 1e6, law.yield_force * 1e3);
        fmt::print("  {:>12}  {:>12}  {:>14}  {}\n", "overlap_um", "force_mN", "stiffness_N/m", "regime");
        for (std::size_t w = 0; w < waypoints.size(); ++w) {
            const auto& s = samples[w * static_cast<std::size_t>(o.steps)];
            fmt::print("  {:12.4f}  {:12.5g}  {:14.5g}  {}\n", s.overlap * 1e6, s.state.force * 1e3, s.state.stiffness,
                       contact::regime_name(s.state.regime));
        }
        fmt::print("  work done on the contact along the path: {:.5g} uJ\n", contact::path_work(samples) * 1e6);
        fmt::print("  wrote {}\n", o.out);
    }
    if (!o.plot.empty()) {
        io::plot_png({o.plot, fmt::format("{}: {} law, {} contact, R = {:.0f} um", m.name, o.model, o.against, radius * 1e6),
                      "overlap (um)", "normal force (mN)",
                      {{o.out, "overlap_m", "force_N", "force", 1e6, 1e3, "", ""}}, false});
        fmt::print("  wrote {}\n", o.plot);
    }
}

}  // namespace

void add_contact(CLI::App& app) {
    auto options = std::make_shared<ContactOptions>();
    CLI::App* sub = app.add_subcommand("contact", "force–overlap path of one granule pair (CSV: overlap_m, force_N, "
                                                  "stiffness_N_per_m, regime)");
    sub->add_option("--material", options->material, "material card (TOML)")->required();
    sub->add_option("--against", options->against, "second body")->check(CLI::IsMember({"particle", "wall"}));
    sub->add_option("--radius", options->radius, "granule radius with units, e.g. \"200 um\" (default: half the "
                                                 "Sauter diameter of the card's size distribution)");
    sub->add_option("--path", options->path, "overlap waypoints, e.g. \"0, 8 um, 3 um, 12 um, 0\"");
    sub->add_option("--model", options->model, "normal law")->check(CLI::IsMember(normal_model_choices()));
    sub->add_option("--steps", options->steps, "steps per path segment")->check(CLI::Range(1, 1000000));
    sub->add_option("--out", options->out, "CSV output (default: standard output)");
    sub->add_option("--plot", options->plot, "PNG plot of force against overlap (needs --out)");
    sub->callback([options] { run(*options); });
}

}  // namespace granpress::cli::commands
