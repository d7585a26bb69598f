// Sparse byte store shared by the memory models (SRAM banks, host RAM): 64 KiB pages allocated on
// first write, unwritten bytes read as zero, so that hundreds of 8 MB boards fit in host memory.
// Plain C++, no SystemC: the owning module does the timing, range checks and reporting.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace demvp::sc {

class SparseMemory {
 public:
  static constexpr uint64_t page_bytes = 64 * 1024;

  explicit SparseMemory(uint64_t size_bytes) : m_size(size_bytes) {}

  uint64_t size() const { return m_size; }
  // True when [offset, offset + bytes) lies inside the memory (overflow-safe).
  bool contains(uint64_t offset, uint64_t bytes) const {
    return offset <= m_size && bytes <= m_size - offset;
  }
  // Callers check contains() first; these do not range-check.
  void read(uint64_t offset, uint8_t* dst, uint64_t bytes) const;
  void write(uint64_t offset, const uint8_t* src, uint64_t bytes);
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
  uint64_t pages_allocated() const { return m_pages.size(); }

 private:
  uint64_t m_size;
  std::unordered_map<uint64_t, std::unique_ptr<uint8_t[]>> m_pages;  // page index -> page
};

}  // namespace demvp::sc
