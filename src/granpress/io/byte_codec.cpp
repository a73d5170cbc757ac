#include "granpress/io/byte_codec.hpp"

#include <bit>

#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::io {

void ByteWriter::u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
}

void ByteWriter::u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
}

void ByteWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }

void ByteWriter::string(std::string_view s) {
    count(s.size());
    raw(s);
}

void ByteReader::fail(const std::string& reason) const {
    throw InputError(fmt::format("{}: {} at byte {}", what_, reason, at_));
}

std::string_view ByteReader::take(std::size_t n) {
    if (n > remaining()) fail(fmt::format("truncated: {} bytes wanted, {} left", n, remaining()));
    const std::string_view s = in_.substr(at_, n);
    at_ += n;
    return s;
}

std::uint8_t ByteReader::u8() { return static_cast<std::uint8_t>(take(1)[0]); }

std::uint32_t ByteReader::u32() {
    const std::string_view b = take(4);
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b[k])) << (8 * k);
    return v;
}

std::uint64_t ByteReader::u64() {
    const std::string_view b = take(8);
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[k])) << (8 * k);
    return v;
}

double ByteReader::f64() { return std::bit_cast<double>(u64()); }

bool ByteReader::boolean() {
    const std::uint8_t v = u8();
    if (v > 1) fail(fmt::format("a boolean is 0 or 1, not {}", v));
    return v == 1;
}

std::string ByteReader::string() {
    const std::size_t n = count(1);
    return std::string(take(n));
}

std::string_view ByteReader::raw(std::size_t n) { return take(n); }

std::size_t ByteReader::count(std::size_t min_element_bytes) {
    const std::uint64_t n = u64();
    if (min_element_bytes > 0 && n > remaining() / min_element_bytes)
        fail(fmt::format("a sequence of {} elements does not fit in the {} bytes left", n, remaining()));
    return static_cast<std::size_t>(n);
}

}  // namespace granpress::io
