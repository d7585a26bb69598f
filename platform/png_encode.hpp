// A minimal PNG encoder (8-bit RGB, no interlace, filter "none") with its own deflate: one
// fixed-Huffman block whose matches repeat the previous pixel or the scanline above, so no
// compression library is needed and the bytes depend on the pixels only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace demvp {

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc = 0);      // as PNG chunks use it
uint32_t adler32(const uint8_t* data, size_t n, uint32_t adler = 1);  // as zlib streams use it

// rgb: width x height pixels, row by row from the top, 3 bytes each. Returns the file's bytes.
std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace demvp
