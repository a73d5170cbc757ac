#pragma once
// Little-endian binary encoding for checkpoints: fixed-width integers, doubles by their exact
// bits (std::bit_cast), length-prefixed strings and sequences, vectors and byte-sized enums. The reader checks every length
// against what is left, so a damaged file fails with a message instead of reading past its end.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "granpress/core/vec3.hpp"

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

// Sequences (a count, then the elements) and the small types every checkpoint section uses.
template <class T, class Put>
void put_seq(ByteWriter& w, const std::vector<T>& v, Put put_one) {
    w.count(v.size());
    for (const T& x : v) put_one(w, x);
}
template <class T, class Get>
void get_seq(ByteReader& r, std::vector<T>& v, std::size_t min_bytes, Get get_one) {
    const std::size_t n = r.count(min_bytes);
    v.clear();
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(get_one(r));
}

inline void put_vec3(ByteWriter& w, const Vec3& v) {
    w.f64(v.x);
    w.f64(v.y);
    w.f64(v.z);
}
inline Vec3 get_vec3(ByteReader& r) {
    Vec3 v;
    v.x = r.f64();
    v.y = r.f64();
    v.z = r.f64();
    return v;
}
inline void put_f64(ByteWriter& w, double v) { w.f64(v); }
inline double get_f64(ByteReader& r) { return r.f64(); }
inline void put_u32(ByteWriter& w, std::uint32_t v) { w.u32(v); }
inline std::uint32_t get_u32(ByteReader& r) { return r.u32(); }
inline void put_string(ByteWriter& w, const std::string& s) { w.string(s); }
inline std::string get_string(ByteReader& r) { return r.string(); }

inline void put_vec3s(ByteWriter& w, const std::vector<Vec3>& v) { put_seq(w, v, put_vec3); }
inline void get_vec3s(ByteReader& r, std::vector<Vec3>& v) { get_seq(r, v, 24, get_vec3); }
inline void put_doubles(ByteWriter& w, const std::vector<double>& v) { put_seq(w, v, put_f64); }
inline void get_doubles(ByteReader& r, std::vector<double>& v) { get_seq(r, v, 8, get_f64); }
inline void put_indices(ByteWriter& w, const std::vector<std::uint32_t>& v) { put_seq(w, v, put_u32); }
inline void get_indices(ByteReader& r, std::vector<std::uint32_t>& v) { get_seq(r, v, 4, get_u32); }

// An enum stored as a byte, checked on the way in: a value past the last is refused.
template <class E>
E get_enum(ByteReader& r, int count, const char* name) {
    const std::uint8_t v = r.u8();
    if (v >= count) r.fail(fmt::format("{} {} is not one of the {} known values", name, v, count));
    return static_cast<E>(v);
}

}  // namespace granpress::io
