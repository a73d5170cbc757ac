#pragma once
// Little-endian binary encoding for checkpoints: fixed-width integers, doubles by their exact
// bits (std::bit_cast), length-prefixed strings and sequences. The reader checks every length
// against what is left, so a damaged file fails with a message instead of reading past its end.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace granpress::io {

class ByteWriter {
public:
    void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
    void f64(double v);
    void boolean(bool v) { u8(v ? 1 : 0); }
    void string(std::string_view s);
    void raw(std::string_view s) { out_.append(s); }
    // A length before a sequence of `n` elements.
    void count(std::size_t n) { u64(n); }

    const std::string& bytes() const { return out_; }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

// Reads what ByteWriter wrote; InputError "<what>: <reason> at byte <offset>" on any mismatch.
class ByteReader {
public:
    ByteReader(std::string_view bytes, std::string what) : in_(bytes), what_(std::move(what)) {}

    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
    double f64();
    bool boolean();
    std::string string();
    std::string_view raw(std::size_t n);
    // The length of a sequence whose elements take at least `min_element_bytes` each: checked
    // against the bytes left, so that a damaged length cannot ask for a huge allocation.
    std::size_t count(std::size_t min_element_bytes);

    std::size_t offset() const { return at_; }
    std::size_t remaining() const { return in_.size() - at_; }
    bool at_end() const { return at_ == in_.size(); }
    const std::string& what() const { return what_; }
    [[noreturn]] void fail(const std::string& reason) const;

private:
    std::string_view take(std::size_t n);

    std::string_view in_;
    std::string what_;
    std::size_t at_ = 0;
};

}  // namespace granpress::io
