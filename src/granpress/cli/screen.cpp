// granpress screen: a table of formulations × targets on the effective medium (issue 6).
#include <unistd.h>

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "granpress/analysis/compaction_summary.hpp"
#include "granpress/analysis/screening.hpp"
#include "granpress/dem/die_compaction.hpp"
#include "granpress/cli/common.hpp"
#include "granpress/core/error.hpp"
#include "granpress/core/interrupt.hpp"
#include "granpress/core/parallel_map.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"
#include "granpress/io/dem_card.hpp"
#include "granpress/io/medium_card.hpp"
#include "granpress/io/screen_card.hpp"

namespace granpress::cli::commands {
namespace {

struct ScreenOptions {
    std::string grid, out, markdown, integrator = "cohortwise";
    int threads = 1;
    int points = 60;
    int dem_check = 0;
};

// DEM beside the medium on chosen rows (--dem-check): the same targets from a full-particle run
// of the grid's scenario ([die], [protocol], [dem]).
struct DemCheck {
    std::string status = "not run";
    std::vector<std::optional<double>> density_at_pressure, pressure_at_density;
    std::optional<double> elastic_recovery;
    double seconds = 0.0;
};

DemCheck dem_check_row(const Formulation& f, const io::ScreenCard& grid) {
    DemCheck out;
    if (f.components.size() != 1) {
        out.status = "DEM check needs a single material (mixtures are not filled by the DEM engine yet)";
        return out;
    }
    try {
        dem::DieRunInput in;
        in.material = f.components.front().material;
        in.die = grid.scenario.die;
        in.fill = grid.scenario.fill;
        in.protocol = grid.scenario.protocol;
        in.settings = io::read_dem_section(grid.scenario.dem);
        std::vector<double> pressure, density;
        dem::DieObservers obs;
        obs.on_sample = [&](const dem::CurveRow& row) {
            if (row.phase != "loading" || (!density.empty() && !(row.bed.relative_density > density.back()))) return;
            density.push_back(row.bed.relative_density);
            pressure.push_back(row.bed.upper_punch_pressure);
        };
        obs.on_progress = [](double, const dem::BedState&) {
            if (interrupt_requested()) throw Interrupted("stopped by a signal during a DEM check");
        };
        obs.on_fill_check = [](double) {
            if (interrupt_requested()) throw Interrupted("stopped by a signal during a DEM check");
        };
        const auto start = std::chrono::steady_clock::now();
        const dem::DieRunResult r = dem::run_die_compaction(in, obs);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (double target : grid.target_pressures)
            out.density_at_pressure.push_back(analysis::density_at_first_pressure(pressure, density, target));
        for (double target : grid.target_densities) out.pressure_at_density.push_back(analysis::pressure_at_density(density, pressure, target));
        if (r.unloaded) out.elastic_recovery = r.elastic_recovery;
        out.status = "ok";
    } catch (const InputError& e) {
        out.status = std::string("bad input: ") + e.what();
    } catch (const NumericalError& e) {
        out.status = std::string("numerical failure: ") + e.what();
    }
    return out;
}

// The K rows to check: the extremes of the grid by the medium's density at the peak, then
// evenly spaced ranks between them.
std::vector<std::size_t> extreme_rows(const std::vector<analysis::ScreenOutcome>& results, int count) {
    std::vector<std::size_t> ok;
    for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].status == "ok") ok.push_back(i);
    std::stable_sort(ok.begin(), ok.end(), [&](std::size_t a, std::size_t b) { return results[a].max_density < results[b].max_density; });
    std::vector<std::size_t> out;
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(count), ok.size());
    for (std::size_t j = 0; j < k; ++j) {
        const std::size_t rank = k == 1 ? 0 : j * (ok.size() - 1) / (k - 1);
        if (out.empty() || out.back() != ok[rank]) out.push_back(ok[rank]);
    }
    std::sort(out.begin(), out.end());
    return out;
}

analysis::ScreenSetup setup_from(const io::ScreenCard& grid, const ScreenOptions& o) {
    analysis::ScreenSetup setup;
    if (grid.scenario.medium) io::read_medium_card(*grid.scenario.medium, setup.settings);
    const Protocol& p = grid.scenario.protocol;
    setup.request.target_pressure = p.target_pressure;
    setup.request.target_density = p.target_density;
    setup.request.unload = p.unload;
    setup.request.reload = false;  // a screen reports the first load–unload cycle
    setup.request.points = o.points;
    setup.integrator = integrator_flag(o.integrator);
    setup.die = grid.scenario.die;
    setup.fill = grid.scenario.fill;
    setup.target_pressures = grid.target_pressures;
    setup.target_densities = grid.target_densities;
    return setup;
}

std::vector<std::string> header_of(const io::ScreenCard& grid, bool with_dem) {
    std::vector<std::string> h = grid.input_columns;
    for (double p : grid.target_pressures) h.push_back(fmt::format("density_at_{:g}MPa", p * 1e-6));
    for (double d : grid.target_densities) h.push_back(fmt::format("pressure_at_density_{:g}_Pa", d));
    for (const char* c : {"heckel_yield_pressure_Pa", "kawakita_a", "kawakita_b_per_Pa", "elastic_recovery",
                          "radial_to_axial_ratio", "lower_to_upper_punch_ratio", "max_relative_density",
                          "peak_pressure_Pa", "status"})
        h.emplace_back(c);
    if (with_dem) {
        for (double p : grid.target_pressures) h.push_back(fmt::format("dem_density_at_{:g}MPa", p * 1e-6));
        for (double d : grid.target_densities) h.push_back(fmt::format("dem_pressure_at_density_{:g}_Pa", d));
        for (const char* c : {"dem_elastic_recovery", "dem_seconds", "dem_status"}) h.emplace_back(c);
    }
    return h;
}

io::CsvCell number_or_blank(const std::optional<double>& v) {
    return v ? io::CsvCell(*v) : io::CsvCell(std::string());
}

std::vector<io::CsvCell> row_of(const io::ScreenRow& row, const analysis::ScreenOutcome& r, const io::ScreenCard& grid) {
    std::vector<io::CsvCell> cells(row.inputs.begin(), row.inputs.end());
    const bool ok = r.status == "ok";
    for (std::size_t i = 0; i < grid.target_pressures.size(); ++i)
        cells.push_back(ok ? number_or_blank(r.density_at_pressure[i]) : io::CsvCell(std::string()));
    for (std::size_t i = 0; i < grid.target_densities.size(); ++i)
        cells.push_back(ok ? number_or_blank(r.pressure_at_density[i]) : io::CsvCell(std::string()));
    if (ok) {
        for (const auto& v : {r.heckel_yield_pressure, r.kawakita_a, r.kawakita_b, r.elastic_recovery}) cells.push_back(number_or_blank(v));
        for (double v : {r.radial_to_axial_ratio, r.lower_to_upper_ratio, r.max_density, r.peak_pressure})
            cells.push_back(v);
    } else {
        for (int i = 0; i < 8; ++i) cells.push_back(std::string());
    }
    // The status is the last column; commas would break the CSV.
    std::string status = r.status;
    for (char& c : status)
        if (c == ',' || c == '\n') c = ';';
    cells.push_back(status);
    return cells;
}

std::string markdown_of(const io::CsvTable& table) {
    std::string md = "|";
    for (const auto& h : table.header) md += " " + h + " |";
    md += "\n|";
    for (std::size_t i = 0; i < table.header.size(); ++i) md += " --- |";
    md += "\n";
    for (const auto& row : table.rows) {
        md += "|";
        for (const auto& cell : row) {
            if (auto d = std::get_if<double>(&cell)) md += fmt::format(" {:.4g} |", *d);
            else if (auto l = std::get_if<long>(&cell)) md += fmt::format(" {} |", *l);
            else md += " " + std::get<std::string>(cell) + " |";
        }
        md += "\n";
    }
    return md;
}

void run(const ScreenOptions& o) {
    install_interrupt_handlers();
    const io::ScreenCard grid = io::load_screen_card(o.grid);  // a wrong grid is rejected whole, here
    const analysis::ScreenSetup setup = setup_from(grid, o);
    const std::size_t n = grid.rows.size();
    std::vector<analysis::ScreenOutcome> results(n);
    std::vector<char> finished(n, 0);
    const bool terminal = ::isatty(STDERR_FILENO);
    const auto start = std::chrono::steady_clock::now();
    auto progress = [&](std::size_t done) {
        if (!terminal) return;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = done ? elapsed * static_cast<double>(n - done) / static_cast<double>(done) : 0.0;
        fmt::print(stderr, "\rgranpress screen: {}/{} formulations ({:.0f} %), ETA {:.0f} s   ", done, n,
                   100.0 * static_cast<double>(done) / static_cast<double>(n), eta);
    };
    const std::size_t done = parallel_for_each_index(
        n, std::max(1, o.threads),
        [&](std::size_t i) {
            const io::ScreenRow& row = grid.rows[i];
            if (row.formulation) {
                results[i] = analysis::screen_formulation(*row.formulation, setup);
            } else {
                results[i].status = "bad input: " + row.error;
            }
            finished[i] = 1;
        },
        progress, interrupt_requested);
    if (terminal) fmt::print(stderr, "\n");

    // DEM beside the medium on the extreme rows (after the whole medium screen, so an
    // interruption here still keeps every medium row).
    std::vector<std::optional<DemCheck>> dem(n);
    if (o.dem_check > 0 && done == n) {
        for (std::size_t i : extreme_rows(results, o.dem_check)) {
            if (interrupt_requested()) break;
            fmt::print(stderr, "granpress screen: DEM check of row {} ...\n", i + 1);
            try {
                dem[i] = dem_check_row(*grid.rows[i].formulation, grid);
            } catch (const Interrupted&) {
                break;
            }
        }
    }
    const bool interrupted = done < n || interrupt_requested();
    io::CsvTable table{header_of(grid, o.dem_check > 0), {}};
    std::size_t failed = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!finished[i]) continue;  // only an interrupted run leaves rows out
        auto cells = row_of(grid.rows[i], results[i], grid);
        if (o.dem_check > 0) {
            const DemCheck d = dem[i].value_or(DemCheck{});
            for (std::size_t k = 0; k < grid.target_pressures.size(); ++k)
                cells.push_back(k < d.density_at_pressure.size() ? number_or_blank(d.density_at_pressure[k]) : std::string());
            for (std::size_t k = 0; k < grid.target_densities.size(); ++k)
                cells.push_back(k < d.pressure_at_density.size() ? number_or_blank(d.pressure_at_density[k]) : std::string());
            cells.push_back(number_or_blank(d.elastic_recovery));
            cells.push_back(dem[i] ? io::CsvCell(d.seconds) : io::CsvCell(std::string()));
            std::string status = d.status;
            for (char& c : status)
                if (c == ',' || c == '\n') c = ';';
            cells.push_back(status);
        }
        table.add_row(std::move(cells));
        failed += results[i].status != "ok";
    }
    if (interrupted) {
        io::write_file_atomically(o.out + ".partial", table.to_string());
        throw Interrupted(fmt::format("{} of {} formulations done; they are in {}.partial", done, n, o.out));
    }
    io::write_csv(o.out, table);
    if (!o.markdown.empty()) io::write_file_atomically(o.markdown, markdown_of(table));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("granpress screen: {} ({} formulations, {} failed) in {:.2f} s on {} thread(s); wrote {}\n", grid.name,
               n, failed, seconds, std::max(1, o.threads), o.out);
}

}  // namespace

void add_screen(CLI::App& app) {
    auto o = std::make_shared<ScreenOptions>();
    CLI::App* sub = app.add_subcommand("screen", "table of formulations × targets on the effective medium");
    sub->add_option("--grid", o->grid, "screening grid card (models/screens/*.toml)")->required();
    sub->add_option("--out", o->out, "CSV table (one row per formulation)")->required();
    sub->add_option("--markdown", o->markdown, "the same table as Markdown");
    sub->add_option("--threads", o->threads, "worker threads")->check(CLI::Range(1, 256));
    sub->add_option("--integrator", o->integrator, integrator_help("medium solver of every row"))
        ->check(CLI::IsMember({"cohortwise", "cvode", "odeint", "algebraic"}));
    sub->add_option("--points", o->points, "output points per phase of each curve")->check(CLI::Range(10, 100000));
    sub->add_option("--dem-check", o->dem_check,
                    "also run DEM (the grid's scenario) on K rows, the extremes of the grid, in dem_* columns")
        ->check(CLI::Range(0, 1000));
    sub->callback([o] { run(*o); });
}

}  // namespace granpress::cli::commands
