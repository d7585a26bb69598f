#include "modules/sparse_memory.hpp"

#include <algorithm>
#include <cstring>

namespace demvp::sc {

void SparseMemory::read(uint64_t offset, uint8_t* dst, uint64_t bytes) const {
  while (bytes > 0) {
    const uint64_t page = offset / page_bytes;
    const uint64_t in_page = offset % page_bytes;
    const uint64_t n = std::min(bytes, page_bytes - in_page);
    const auto it = m_pages.find(page);
    if (it == m_pages.end()) {
      std::memset(dst, 0, n);
    } else {
      std::memcpy(dst, it->second.get() + in_page, n);
    }
    offset += n;
    dst += n;
    bytes -= n;
  }
}

void SparseMemory::write(uint64_t offset, const uint8_t* src, uint64_t bytes) {
  while (bytes > 0) {
    const uint64_t page = offset / page_bytes;
    const uint64_t in_page = offset % page_bytes;
    const uint64_t n = std::min(bytes, page_bytes - in_page);
    auto& p = m_pages[page];
    if (!p) {
      p = std::make_unique<uint8_t[]>(page_bytes);  // value-initialised: zero
    }
    std::memcpy(p.get() + in_page, src, n);
    offset += n;
    src += n;
    bytes -= n;
  }
}

}  // namespace demvp::sc
