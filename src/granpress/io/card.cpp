#include "granpress/io/card.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "granpress/core/error.hpp"

namespace granpress::io {

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    const bool above = min_inclusive ? v >= min : v > min;
    const bool below = max_inclusive ? v <= max : v < max;
    return above && below;
}

std::string Range::describe(const Dimension& d) const {
    auto show = [&](double v) {
        const std::string unit = d == dim::none ? "" : (d == dim::pressure ? " Pa" : d == dim::length ? " m"
                                                        : d == dim::density ? " kg/m3" : d == dim::time ? " s"
                                                        : d == dim::speed ? " m/s" : " (SI)");
        return fmt::format("{:g}{}", v, unit);
    };
    const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
    if (has_min && has_max)
        return fmt::format("{}{}, {}{}", min_inclusive ? "[" : "(", show(min), show(max), max_inclusive ? "]" : ")");
    if (has_min) return fmt::format("{} {}", min_inclusive ? ">=" : ">", show(min));
    if (has_max) return fmt::format("{} {}", max_inclusive ? "<=" : "<", show(max));
    return "any finite value";
}

CardTable::CardTable(std::shared_ptr<const toml::table> document, const toml::table* table, std::string file,
                     std::string section)
    : document_(std::move(document)), table_(table), file_(std::move(file)), section_(std::move(section)),
      consumed_(std::make_shared<std::set<std::string>>()) {}

const toml::node* CardTable::node(std::string_view key) const {
    consumed_->insert(std::string(key));
    return table_->get(key);
}

bool CardTable::has(std::string_view key) const { return table_->contains(key); }
bool CardTable::is_table(std::string_view key) const {
    const toml::node* n = table_->get(key);
    return n && n->is_table();
}

std::string CardTable::where(std::string_view key) const {
    const toml::node* n = table_->get(key);
    const auto& source = n ? n->source() : table_->source();
    if (source.begin.line == 0) return file_;
    return fmt::format("{}:{}", file_, source.begin.line);
}

namespace {
// Messages are one line: control characters from the card (a multi-line string value, a quoted
// key with "\n") are shown escaped.
std::string one_line(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += ' ';
        else if (static_cast<unsigned char>(c) < 0x20) out += '?';
        else out += c;
    }
    return out;
}
}  // namespace

void CardTable::fail(std::string_view key, const std::string& message) const {
    const std::string qualified = section_.empty() ? std::string(key) : section_ + "." + std::string(key);
    throw InputError(one_line(fmt::format("{}: key '{}': {}", where(key), qualified, message)));
}

double CardTable::to_quantity(std::string_view key, const toml::node& n, const Dimension& dimension,
                              const Range& range) const {
    double value = 0.0;
    const std::string allowed = fmt::format("allowed: a {} in {}", dimension_name(dimension), range.describe(dimension));
    if (auto s = n.as_string()) {
        try {
            value = parse_quantity_as(s->get(), dimension);
        } catch (const InputError& e) {
            fail(key, fmt::format("{} ({})", e.what(), allowed));
        }
    } else if (auto i = n.as_integer()) {
        value = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
        value = f->get();
    } else {
        fail(key, fmt::format("expected a {} (a number in SI or a string such as {})", dimension_name(dimension),
                              example_units(dimension)));
    }
    if (!std::isfinite(value)) fail(key, fmt::format("must be finite, NaN and inf are not allowed ({})", allowed));
    if (!range.contains(value))
        fail(key, fmt::format("value {:g} is outside the allowed range {}", value, range.describe(dimension)));
    return value;
}

double CardTable::quantity(std::string_view key, const Dimension& dimension, const Range& range) const {
    const toml::node* n = node(key);
    if (!n)
        fail_missing(key, fmt::format("a {} in {}", dimension_name(dimension), range.describe(dimension)));
    return to_quantity(key, *n, dimension, range);
}

std::optional<double> CardTable::optional_quantity(std::string_view key, const Dimension& dimension,
                                                   const Range& range) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return to_quantity(key, *n, dimension, range);
}

std::vector<double> CardTable::quantity_list(std::string_view key, const Dimension& dimension,
                                             const Range& range) const {
    const toml::node* n = node(key);
    if (!n) fail_missing(key, fmt::format("a list of {} in {}", dimension_name(dimension), range.describe(dimension)));
    const toml::array* a = n->as_array();
    if (!a) return {to_quantity(key, *n, dimension, range)};
    std::vector<double> out;
    for (const toml::node& item : *a) out.push_back(to_quantity(key, item, dimension, range));
    return out;
}

std::vector<std::string> CardTable::string_list(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) fail(key, "missing (a list of strings)");
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected a list of strings, e.g. [\"a.toml\", \"b.toml\"]");
    std::vector<std::string> out;
    for (const toml::node& item : *a) {
        const auto* s = item.as_string();
        if (!s) fail(key, "expected a list of strings, e.g. [\"a.toml\", \"b.toml\"]");
        out.push_back(s->get());
    }
    return out;
}

std::vector<std::vector<double>> CardTable::number_lists(std::string_view key, const Range& range) const {
    const toml::node* n = node(key);
    if (!n) fail(key, "missing (a list of lists of numbers)");
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected a list of lists of numbers, e.g. [[0.9, 0.1], [0.8, 0.2]]");
    std::vector<std::vector<double>> out;
    for (const toml::node& row : *a) {
        const toml::array* r = row.as_array();
        if (!r) fail(key, "expected a list of lists of numbers, e.g. [[0.9, 0.1], [0.8, 0.2]]");
        out.emplace_back();
        for (const toml::node& item : *r) out.back().push_back(to_quantity(key, item, dim::none, range));
    }
    return out;
}

std::optional<long> CardTable::optional_integer(std::string_view key, long min, long max) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* i = n->as_integer();
    if (!i) fail(key, fmt::format("expected an integer in [{}, {}]", min, max));
    const long v = static_cast<long>(i->get());
    if (v < min || v > max) fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", v, min, max));
    return v;
}

long CardTable::integer(std::string_view key, long min, long max) const {
    if (!has(key)) {
        node(key);
        fail_missing(key, fmt::format("an integer in [{}, {}]", min, max));
    }
    return *optional_integer(key, min, max);
}

std::optional<std::string> CardTable::optional_string(std::string_view key,
                                                      const std::vector<std::string>& allowed) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) fail(key, "expected a string");
    std::string v = s->get();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        std::string list;
        for (auto& a : allowed) list += (list.empty() ? "" : ", ") + ('"' + a + '"');
        const std::string near = closest_match(v, allowed);
        fail(key, fmt::format("\"{}\" is not one of {}{}", v, list,
                              near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
    }
    return v;
}

std::string CardTable::string(std::string_view key, const std::vector<std::string>& allowed) const {
    if (!has(key)) {
        node(key);
        std::string what = "a string";
        for (auto& a : allowed) what += (what == "a string" ? ": one of " : ", ") + ('"' + a + '"');
        fail_missing(key, what);
    }
    return *optional_string(key, allowed);
}

std::optional<bool> CardTable::optional_boolean(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* b = n->as_boolean();
    if (!b) fail(key, "expected true or false");
    return b->get();
}

std::optional<CardTable> CardTable::subtable(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::table* t = n->as_table();
    if (!t) fail(key, "expected a table ([" + std::string(key) + "])");
    return CardTable(document_, t, file_, section_.empty() ? std::string(key) : section_ + "." + std::string(key));
}

std::vector<CardTable> CardTable::table_array(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) fail(key, "expected an array of tables ([[" + std::string(key) + "]])");
    std::vector<CardTable> out;
    std::size_t index = 0;
    for (const toml::node& item : *a)
        out.emplace_back(document_, item.as_table(), file_,
                         fmt::format("{}{}[{}]", section_.empty() ? "" : section_ + ".", key, index++));
    return out;
}

std::vector<std::string> CardTable::keys() const {
    // In the order they appear in the file (toml++ iterates sorted), so that tables built from a
    // card (a screen's columns) follow the author's order.
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::string>> ordered;
    for (auto&& [k, v] : *table_)
        ordered.push_back({{k.source().begin.line, k.source().begin.column}, std::string(k.str())});
    std::stable_sort(ordered.begin(), ordered.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (auto& [position, key] : ordered) out.push_back(std::move(key));
    return out;
}

namespace {
// Optimal-string-alignment distance: Levenshtein with transposition of neighbours as one edit.
std::size_t typo_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}
}  // namespace

void CardTable::fail_missing(std::string_view key, const std::string& expected) const {
    // A misspelt required key shows up here first, before finish() could call it unknown.
    std::vector<std::string> unread;
    for (auto&& [k, v] : *table_)
        if (!consumed_->count(std::string(k.str()))) unread.emplace_back(k.str());
    // Only a one-edit typo counts (a swap of neighbours included): "min_diameter" and
    // "max_diameter" are both real keys, not misspellings of each other.
    std::string hint;
    for (const std::string& u : unread) {
        if (typo_distance(u, key) > 1) continue;
        hint = fmt::format("; is '{}' on line {} a misspelling of it?", u, table_->get(u)->source().begin.line);
        break;
    }
    fail(key, fmt::format("missing ({}){}", expected, hint));
}

void CardTable::finish() const {
    std::vector<std::string> known(consumed_->begin(), consumed_->end());
    for (auto&& [k, v] : *table_) {
        const std::string key(k.str());
        if (consumed_->count(key)) continue;
        const std::string near = closest_match(key, known);
        fail(key, "unknown key" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
    }
}

CardTable CardTable::with_values(const std::vector<Assignment>& assignments, const std::string& name) const {
    auto copy = std::make_shared<toml::table>(*table_);
    for (const Assignment& a : assignments) {
        toml::table* target = copy.get();
        std::string_view path = a.path;
        for (std::size_t dot; (dot = path.find('.')) != std::string_view::npos; path.remove_prefix(dot + 1)) {
            const std::string_view head = path.substr(0, dot);
            if (!target->contains(head)) target->insert(head, toml::table{});
            target = (*target)[head].as_table();
            if (!target) throw InputError(fmt::format("{}: '{}' is not a table, cannot set '{}'", name, head, a.path));
        }
        if (auto d = std::get_if<double>(&a.value)) target->insert_or_assign(path, *d);
        else if (auto text = std::get_if<std::string>(&a.value)) target->insert_or_assign(path, *text);
        else target->erase(path);
    }
    const toml::table* root = copy.get();
    return CardTable(std::move(copy), root, name, section_);
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        std::vector<std::size_t> row(c.size() + 1);
        for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= word.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= c.size(); ++j) {
                const std::size_t above = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (word[i - 1] == c[j - 1] ? 0 : 1)});
                diagonal = above;
            }
        }
        if (row[c.size()] < best_distance) {
            best_distance = row[c.size()];
            best = c;
        }
    }
    return best;
}

namespace {
CardTable parse(std::string_view text, const std::string& name) {
    try {
        auto document = std::make_shared<toml::table>(toml::parse(text, name));
        const toml::table* root = document.get();
        return CardTable(std::move(document), root, name, "");
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        throw InputError(
            one_line(fmt::format("{}:{}:{}: malformed TOML: {}", name, where.line, where.column, e.description())));
    }
}
}  // namespace

std::string read_card_text(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(fmt::format("{}: cannot open card (this is a directory, not a TOML file)", path));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open card (no such file or not readable)", path));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(fmt::format("{}: cannot read card (read error)", path));
    return text.str();
}

CardTable load_card(const std::string& path) { return parse(read_card_text(path), path); }

CardTable parse_card(std::string_view text, const std::string& name) { return parse(text, name); }

}  // namespace granpress::io
