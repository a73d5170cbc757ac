#pragma once
// CSV tables with a header row and SI units in the column names (DESIGN 3). Numbers are written
// with 17 significant digits so that a table read back gives the same doubles.
#include <string>
#include <variant>
#include <vector>

namespace granpress::io {

using CsvCell = std::variant<double, long, std::string>;

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<CsvCell>> rows;

    void add_row(std::vector<CsvCell> row) { rows.push_back(std::move(row)); }
    std::string to_string() const;
};

// Writes atomically (AtomicFile); "-" writes to standard output.
void write_csv(const std::string& path, const CsvTable& table);

// A numeric table read back (strings kept as text): for round-trip tests and for data files.
struct CsvData {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> cells;
    int column(const std::string& name) const;  // -1 when absent
    // The column as doubles; InputError naming file, row and column for a cell that is not a number.
    std::vector<double> numbers(const std::string& name) const;
    std::string source;
};
CsvData read_csv(const std::string& path);
CsvData parse_csv(const std::string& text, const std::string& name);

}  // namespace granpress::io
