#pragma once
// PNG plots through gnuplot (Debian's gnuplot-nox). The data come from a CSV written beside it.
#include <string>
#include <vector>

namespace granpress::io {

struct PlotSeries {
    std::string csv_path;
    std::string x_column, y_column;  // names in the CSV header
    std::string title;
    double x_scale = 1.0, y_scale = 1.0;  // unit conversion for the axes (e.g. 1e6 for µm)
    std::string filter_column;           // optional: plot only rows whose column equals filter_value
    std::string filter_value;
};

struct PlotSpec {
    std::string png_path;
    std::string title, x_label, y_label;
    std::vector<PlotSeries> series;
    bool log_y = false;
};

// Throws InputError when gnuplot is missing or fails; the message says which package to install.
void plot_png(const PlotSpec& spec);

}  // namespace granpress::io
