// Sparse byte store shared by the memory models (SRAM banks, host RAM): 64 KiB pages allocated on
// first write, unwritten bytes read as zero, so that hundreds of 8 MB boards fit in host memory.
// The page table is one pointer per page, sized at construction and never resized: accesses to
// different pages touch different table entries and different pages, so that threads may read and
// write different pages of one memory at the same time without a data race (the same page needs
// the callers' own ordering). Plain C++, no SystemC: the owning module does the timing, range
// checks and reporting.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace demvp::sc {

class SparseMemory {
 public:
  static constexpr uint64_t page_bytes = 64 * 1024;

  explicit SparseMemory(uint64_t size_bytes)
      : m_size(size_bytes), m_pages(static_cast<size_t>((size_bytes + page_bytes - 1) / page_bytes)) {}

  uint64_t size() const { return m_size; }
  // True when [offset, offset + bytes) lies inside the memory (overflow-safe).
  bool contains(uint64_t offset, uint64_t bytes) const {
    return offset <= m_size && bytes <= m_size - offset;
  }
  // True when [offset, offset + bytes) lies inside one page (an empty range always does).
  static bool in_one_page(uint64_t offset, uint64_t bytes) {
    return bytes == 0 || offset / page_bytes == (offset + bytes - 1) / page_bytes;
  }
  // Callers check contains() first; these do not range-check.
  void read(uint64_t offset, uint8_t* dst, uint64_t bytes) const;
  void write(uint64_t offset, const uint8_t* src, uint64_t bytes);
  // In-place access to a range inside one page (in_one_page(); callers check both that and
  // contains() first). view: the range's bytes, where an unwritten page is a shared page of
  // zeros; the pointer shows the bytes as they are until the next write to that page.
  // view_for_write: the page's bytes, the page allocated if it was unwritten; the pointer stays
  // valid as long as the memory (pages never move); offset must lie inside the memory.
  const uint8_t* view(uint64_t offset) const;
  uint8_t* view_for_write(uint64_t offset);
  // Range-checked versions (debug access): false, nothing moved, when out of range.
  bool read_checked(uint64_t offset, void* dst, uint64_t bytes) const {
    if (!contains(offset, bytes)) return false;
    read(offset, static_cast<uint8_t*>(dst), bytes);
    return true;
  }
  bool write_checked(uint64_t offset, const void* src, uint64_t bytes) {
    if (!contains(offset, bytes)) return false;
    write(offset, static_cast<const uint8_t*>(src), bytes);
    return true;
  }
  uint64_t pages_allocated() const { return m_allocated.load(std::memory_order_relaxed); }
  // [offset, offset + bytes) reads as zeros again; the pages wholly inside it are given back.
  // False, nothing changed, when out of range.
  bool discard(uint64_t offset, uint64_t bytes);

 private:
  uint8_t* page_for_write(uint64_t page);  // allocated (zero) on first use
  uint64_t m_size;
  std::vector<std::unique_ptr<uint8_t[]>> m_pages;  // by page index; null: never written
  std::atomic<uint64_t> m_allocated{0};
};

}  // namespace demvp::sc
