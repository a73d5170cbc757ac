#include "granpress/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "granpress/core/error.hpp"
#include "granpress/io/atomic_file.hpp"

namespace granpress::io {
namespace {
void write_cell(std::string& out, const CsvCell& cell) {
    if (auto d = std::get_if<double>(&cell)) out += fmt::format("{:.17g}", *d);
    else if (auto l = std::get_if<long>(&cell)) out += std::to_string(*l);
    else out += std::get<std::string>(cell);
}
}  // namespace

std::string CsvTable::to_string() const {
    std::string out;
    for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
    out += '\n';
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out += ',';
            write_cell(out, row[i]);
        }
        out += '\n';
    }
    return out;
}

void write_csv(const std::string& path, const CsvTable& table) {
    if (path == "-") {
        std::cout << table.to_string();
        return;
    }
    write_file_atomically(path, table.to_string());
}

int CsvData::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

std::vector<double> CsvData::numbers(const std::string& name) const {
    const int c = column(name);
    if (c < 0) throw InputError(fmt::format("{}: no column '{}' in the header", source, name));
    std::vector<double> out;
    out.reserve(cells.size());
    for (std::size_t r = 0; r < cells.size(); ++r) {
        const std::string& text = cells[r][static_cast<std::size_t>(c)];
        double v = 0.0;
        const char* begin = text.data();
        if (!text.empty() && text.front() == '+') ++begin;
        auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), v);
        if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
            throw InputError(fmt::format("{}:{}: column '{}': \"{}\" is not a finite number", source, r + 2, name, text));
        out.push_back(v);
    }
    return out;
}

CsvData parse_csv(const std::string& text, const std::string& name) {
    CsvData data;
    data.source = name;
    std::istringstream in(text);
    std::string line;
    std::size_t line_number = 0;
    auto split = [](const std::string& l) {
        std::vector<std::string> fields;
        std::string field;
        for (char ch : l) {
            if (ch == ',') {
                fields.push_back(field);
                field.clear();
            } else if (ch != '\r') {
                field += ch;
            }
        }
        fields.push_back(field);
        for (auto& f : fields) {  // trim spaces around fields
            const auto b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
            f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
        }
        return fields;
    };
    while (std::getline(in, line)) {
        ++line_number;
        if (line.empty() || line[0] == '#') continue;
        if (data.header.empty()) {
            data.header = split(line);
            continue;
        }
        auto fields = split(line);
        if (fields.size() != data.header.size())
            throw InputError(fmt::format("{}:{}: {} fields, the header has {}", name, line_number, fields.size(),
                                         data.header.size()));
        data.cells.push_back(std::move(fields));
    }
    if (data.header.empty()) throw InputError(fmt::format("{}: empty file (expected a header row)", name));
    return data;
}

CsvData read_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open (no such file or not readable)", path));
    std::ostringstream text;
    text << in.rdbuf();
    return parse_csv(text.str(), path);
}

}  // namespace granpress::io
