#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as in zlib and PNG) of a byte string: the
// checksum of checkpoint payloads. It catches every burst of up to 32 flipped bits; the check
// value of "123456789" is 0xCBF43926.
#include <cstdint>
#include <string_view>

namespace granpress::io {

std::uint32_t crc32(std::string_view bytes);

}  // namespace granpress::io
