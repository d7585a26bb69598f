#include "modules/sparse_memory.hpp"

#include <algorithm>
#include <cstring>

namespace demvp::sc {

namespace {
// What an unwritten page holds.
alignas(64) const uint8_t kZeroPage[SparseMemory::page_bytes] = {};
}  // namespace

uint8_t* SparseMemory::page_for_write(uint64_t page) {
  std::unique_ptr<uint8_t[]>& p = m_pages[static_cast<size_t>(page)];
  if (!p) {
    p = std::make_unique<uint8_t[]>(page_bytes);  // value-initialised: zero
    m_allocated.fetch_add(1, std::memory_order_relaxed);
  }
  return p.get();
}

void SparseMemory::read(uint64_t offset, uint8_t* dst, uint64_t bytes) const {
  while (bytes > 0) {
    const uint64_t page = offset / page_bytes;
    const uint64_t in_page = offset % page_bytes;
    const uint64_t n = std::min(bytes, page_bytes - in_page);
    const uint8_t* p = m_pages[static_cast<size_t>(page)].get();
    if (p == nullptr) {
      std::memset(dst, 0, n);
    } else {
      std::memcpy(dst, p + in_page, n);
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
    std::memcpy(page_for_write(page) + in_page, src, n);
    offset += n;
    src += n;
    bytes -= n;
  }
}

bool SparseMemory::discard(uint64_t offset, uint64_t bytes) {
  if (!contains(offset, bytes)) return false;
  while (bytes > 0) {
    const uint64_t page = offset / page_bytes;
    const uint64_t in_page = offset % page_bytes;
    const uint64_t n = std::min(bytes, page_bytes - in_page);
    std::unique_ptr<uint8_t[]>& p = m_pages[static_cast<size_t>(page)];
    if (p && n == page_bytes) {
      p.reset();
      m_allocated.fetch_sub(1, std::memory_order_relaxed);
    } else if (p) {
      std::memset(p.get() + in_page, 0, n);
    }
    offset += n;
    bytes -= n;
  }
  return true;
}

const uint8_t* SparseMemory::view(uint64_t offset) const {
  const uint64_t page = offset / page_bytes;
  const uint8_t* p = page < m_pages.size() ? m_pages[static_cast<size_t>(page)].get() : nullptr;
  return (p != nullptr ? p : kZeroPage) + offset % page_bytes;
}

uint8_t* SparseMemory::view_for_write(uint64_t offset) {
  return page_for_write(offset / page_bytes) + offset % page_bytes;
}

}  // namespace demvp::sc
