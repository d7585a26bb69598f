#include "png_encode.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace demvp {

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

uint32_t adler32(const uint8_t* data, size_t n, uint32_t adler) {
  uint32_t a = adler & 0xFFFFu, b = adler >> 16;
  for (size_t i = 0; i < n; ++i) {
    a = (a + data[i]) % 65521u;
    b = (b + a) % 65521u;
  }
  return (b << 16) | a;
}

namespace {

// Deflate bit stream (RFC 1951): bits LSB first, Huffman codes MSB first.
class BitWriter {
 public:
  explicit BitWriter(std::string& out) : m_out(out) {}
  void bits(uint32_t v, int n) {  // n low bits of v, LSB first
    for (int i = 0; i < n; ++i) bit((v >> i) & 1u);
  }
  void code(uint32_t c, int n) {  // a Huffman code of n bits, MSB first
    for (int i = n - 1; i >= 0; --i) bit((c >> i) & 1u);
  }
  void flush() {
    if (m_n) m_out += static_cast<char>(m_acc);
    m_acc = 0;
    m_n = 0;
  }

 private:
  void bit(uint32_t b) {
    m_acc |= static_cast<uint8_t>(b << m_n);
    if (++m_n == 8) flush();
  }
  std::string& m_out;
  uint8_t m_acc = 0;
  int m_n = 0;
};

// The fixed literal/length code of RFC 1951 section 3.2.6.
void literal(BitWriter& w, unsigned sym) {
  if (sym < 144) w.code(0x30 + sym, 8);
  else if (sym < 256) w.code(0x190 + sym - 144, 9);
  else if (sym < 280) w.code(sym - 256, 7);
  else w.code(0xC0 + sym - 280, 8);
}

void match(BitWriter& w, unsigned len, unsigned dist) {
  static const unsigned lbase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27,
                                     31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static const int lextra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static const unsigned dbase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
                                     257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145,
                                     8193, 12289, 16385, 24577};
  int l = 28;
  while (lbase[l] > len) --l;
  literal(w, 257 + static_cast<unsigned>(l));
  w.bits(len - lbase[l], lextra[l]);
  int d = 29;
  while (dbase[d] > dist) --d;
  w.code(static_cast<uint32_t>(d), 5);
  w.bits(dist - dbase[d], d < 4 ? 0 : d / 2 - 1);
}

// One fixed-Huffman block. Matches are looked for at two distances only: one pixel back and
// one scanline up, which is what flat-coloured drawings repeat; enough for a 10-50x smaller
// file than stored blocks, in one pass.
std::string deflate_fixed(const std::vector<uint8_t>& raw, size_t stride) {
  std::string out;
  BitWriter w(out);
  w.bits(1, 1);  // BFINAL
  w.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  const size_t n = raw.size();
  const size_t dists[2] = {3, stride <= 32768 ? stride : 3};
  for (size_t i = 0; i < n;) {
    size_t best = 0, best_d = 0;
    for (size_t d : dists) {
      if (d > i) continue;
      size_t l = 0;
      while (l < 258 && i + l < n && raw[i + l] == raw[i + l - d]) ++l;
      if (l > best) {
        best = l;
        best_d = d;
      }
    }
    if (best >= 3) {
      match(w, static_cast<unsigned>(best), static_cast<unsigned>(best_d));
      i += best;
    } else {
      literal(w, raw[i++]);
    }
  }
  literal(w, 256);  // end of block
  w.flush();
  return out;
}

void put32(std::string& s, uint32_t v) {
  for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>((v >> sh) & 0xFFu);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.append(type, 4);
  out += data;
  put32(out, crc32(reinterpret_cast<const uint8_t*>(out.data() + start), out.size() - start));
}

}  // namespace

std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb) {
  const size_t row = static_cast<size_t>(width) * 3;
  if (width < 1 || height < 1 || rgb.size() != row * static_cast<size_t>(height))
    throw std::invalid_argument("encode_png: the pixel buffer does not match the size");
  // Scanlines, each behind filter byte 0 (none).
  std::vector<uint8_t> raw;
  raw.reserve((row + 1) * static_cast<size_t>(height));
  for (size_t y = 0; y < static_cast<size_t>(height); ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + static_cast<std::ptrdiff_t>(row * y),
               rgb.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)));
  }
  // zlib header (deflate, 32 KiB window, no dictionary, check bits), one block, Adler-32.
  std::string z("\x78\x01", 2);
  z += deflate_fixed(raw, row + 1);
  put32(z, adler32(raw.data(), raw.size()));

  std::string ihdr;
  put32(ihdr, static_cast<uint32_t>(width));
  put32(ihdr, static_cast<uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
  std::string out("\x89PNG\r\n\x1a\n", 8);
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

}  // namespace demvp
