#pragma once
// Reading TOML cards by hand-checked keys. Every value read names its file, line, key and the
// allowed range when it is wrong; keys never read are reported at finish() with a "did you mean".
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "granpress/core/quantity.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace granpress::io {

struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_inclusive = true;
    bool max_inclusive = true;

    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
    static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
    static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
    static Range open(double lo, double hi) { return {lo, hi, false, false}; }
    static Range left_open(double lo, double hi) { return {lo, hi, false, true}; }
    bool contains(double v) const;
    std::string describe(const Dimension& d) const;
};

// One table of a card (the root or a [section]); copies share the parsed document.
class CardTable {
public:
    CardTable(std::shared_ptr<const toml::table> document, const toml::table* table, std::string file,
              std::string section);

    const std::string& file() const { return file_; }
    const std::string& section() const { return section_; }
    bool has(std::string_view key) const;
    bool is_table(std::string_view key) const;

    // A quantity with units (or an SI number); required unless read through the optional_ form.
    double quantity(std::string_view key, const Dimension& dimension, const Range& range) const;
    std::optional<double> optional_quantity(std::string_view key, const Dimension& dimension,
                                            const Range& range) const;
    double number(std::string_view key, const Range& range) const { return quantity(key, dim::none, range); }
    std::optional<double> optional_number(std::string_view key, const Range& range) const {
        return optional_quantity(key, dim::none, range);
    }
    std::vector<double> quantity_list(std::string_view key, const Dimension& dimension, const Range& range) const;
    std::vector<std::string> string_list(std::string_view key) const;
    // A list of lists of dimensionless numbers ([[0.9, 0.1], [0.8, 0.2]]).
    std::vector<std::vector<double>> number_lists(std::string_view key, const Range& range) const;
    long integer(std::string_view key, long min, long max) const;
    std::optional<long> optional_integer(std::string_view key, long min, long max) const;
    // A string; if `allowed` is not empty it must be one of them.
    std::string string(std::string_view key, const std::vector<std::string>& allowed = {}) const;
    std::optional<std::string> optional_string(std::string_view key,
                                               const std::vector<std::string>& allowed = {}) const;
    std::optional<bool> optional_boolean(std::string_view key) const;
    std::optional<CardTable> subtable(std::string_view key) const;
    // Array of tables ([[key]]).
    std::vector<CardTable> table_array(std::string_view key) const;
    // Keys of this table (for free-form tables such as [provenance]).
    std::vector<std::string> keys() const;

    // A copy of this (root) card with values replaced or added at dotted paths ("size.diameter"):
    // how a screening grid varies a card and still validates every row through the card reader.
    // A value is a number (SI) or a string with units; std::monostate removes the key.
    struct Assignment {
        std::string path;
        std::variant<std::monostate, double, std::string> value;
    };
    CardTable with_values(const std::vector<Assignment>& assignments, const std::string& name) const;

    // Marks a key as known without reading it (it is read elsewhere, e.g. by a subcommand).
    void accept(std::string_view key) const { consumed_->insert(std::string(key)); }
    // Throws for the first key of this table that nothing read: an unknown key.
    void finish() const;
    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    // "missing (<expected>)", with a hint when an unread key of the table looks like a misspelling.
    [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;
    std::string where(std::string_view key) const;  // "file:line" of the key (or of the table)

private:
    const toml::node* node(std::string_view key) const;
    double to_quantity(std::string_view key, const toml::node& n, const Dimension& dimension,
                       const Range& range) const;

    std::shared_ptr<const toml::table> document_;
    const toml::table* table_;
    std::string file_;
    std::string section_;
    std::shared_ptr<std::set<std::string>> consumed_;
};

// Parses a card; InputError "file: cannot open" or "file:line:column: malformed TOML: ...".
CardTable load_card(const std::string& path);
// The card's text as load_card reads it (a checkpoint keeps it: parse_card(text, path) is then
// the same card even if the file has changed since).
std::string read_card_text(const std::string& path);
// Same, from text already in memory (tests, fuzzing); `name` stands in for the file name.
CardTable parse_card(std::string_view text, const std::string& name);

// Levenshtein nearest of `word` in `candidates`, or "" when nothing is close.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace granpress::io
