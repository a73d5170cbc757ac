#include "granpress/io/plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"
#include "granpress/io/csv.hpp"

namespace granpress::io {
namespace {
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}
}  // namespace

void plot_png(const PlotSpec& spec) {
    std::string script = "set terminal pngcairo size 1000,700 enhanced font 'Sans,11'\n";
    const std::string temporary_png = spec.png_path + ".tmp.png";
    script += "set output " + quoted(temporary_png) + "\n";
    script += "set datafile separator ','\nset grid\nset key top left\n";
    script += "set title " + quoted(spec.title) + "\n";
    script += "set xlabel " + quoted(spec.x_label) + "\nset ylabel " + quoted(spec.y_label) + "\n";
    if (spec.log_y) script += "set logscale y\n";
    script += "plot ";
    for (std::size_t i = 0; i < spec.series.size(); ++i) {
        const PlotSeries& s = spec.series[i];
        const CsvData header = read_csv(s.csv_path);
        const int x = header.column(s.x_column) + 1, y = header.column(s.y_column) + 1;
        if (x == 0 || y == 0)
            throw InputError(fmt::format("{}: plot needs columns '{}' and '{}'", s.csv_path, s.x_column, s.y_column));
        std::string ycolumn = fmt::format("(${}*{:g})", y, s.y_scale);
        if (!s.filter_column.empty()) {
            const int f = header.column(s.filter_column) + 1;
            ycolumn = fmt::format("(strcol({})eq{}?${}*{:g}:1/0)", f, quoted(s.filter_value), y, s.y_scale);
        }
        script += fmt::format("{}{} skip 1 using (${}*{:g}):{} with lines lw 2 title {}", i ? ", \\\n  " : "",
                              quoted(s.csv_path), x, s.x_scale, ycolumn, quoted(s.title));
    }
    script += "\n";
    const std::string script_path = spec.png_path + ".gp";
    write_file_atomically(script_path, script);
    const std::string command = fmt::format("gnuplot {} 2>&1", quoted(script_path));
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw InputError("cannot start gnuplot (install the Debian package gnuplot-nox)");
    std::string output;
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
    const int status = pclose(pipe);
    std::filesystem::remove(script_path);
    if (status != 0) {
        std::filesystem::remove(temporary_png);
        throw InputError(fmt::format("gnuplot failed for {} (is the Debian package gnuplot-nox installed?): {}",
                                     spec.png_path, output));
    }
    std::filesystem::rename(temporary_png, spec.png_path);
}

}  // namespace granpress::io
