// A small binary archive for checkpoints (docs/robustness.md). One function
// per class, `void checkpoint(Archive& ar)`, lists the members that make up its state; the same
// function writes them (Archive::saving) and reads them back (Archive::loading), so the two
// directions cannot drift apart. Values are stored little-endian as they are in memory on the
// machines we run on (x86-64, aarch64); the checkpoint file around it carries a version and a
// checksum (platform/top/checkpoint.cpp). A read past the end throws ArchiveError.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace demvp {

struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Archive {
 public:
  static Archive saving() { return Archive(false, {}); }
  static Archive loading(std::string data) { return Archive(true, std::move(data)); }

  bool is_loading() const { return m_loading; }
  const std::string& data() const { return m_data; }
  bool at_end() const { return m_pos == m_data.size(); }

  void bytes(void* p, size_t n) {
    if (m_loading) {
      if (n > m_data.size() - m_pos) throw ArchiveError("the checkpoint ends early (truncated?)");
      std::memcpy(p, m_data.data() + m_pos, n);
      m_pos += n;
    } else {
      m_data.append(static_cast<const char*>(p), n);
    }
  }

  // Arithmetic types and enums.
  template <class T, std::enable_if_t<std::is_arithmetic_v<T> || std::is_enum_v<T>, int> = 0>
  Archive& operator&(T& v) {
    bytes(&v, sizeof v);
    return *this;
  }
  Archive& operator&(std::string& s) {
    uint64_t n = s.size();
    *this & n;
    if (m_loading) {
      check_count(n, 1);
      s.assign(m_data, m_pos, n);
      m_pos += n;
    } else {
      m_data.append(s);
    }
    return *this;
  }
  template <class T>
  Archive& operator&(std::vector<T>& v) {
    uint64_t n = v.size();
    *this & n;
    if (m_loading) {
      check_count(n, 1);
      v.assign(n, T{});
    }
    for (T& x : v) *this & x;
    return *this;
  }
  template <class T, size_t N>
  Archive& operator&(std::array<T, N>& a) {
    for (T& x : a) *this & x;
    return *this;
  }
  template <class A, class B>
  Archive& operator&(std::pair<A, B>& p) {
    return *this & p.first & p.second;
  }
  template <class K, class V>
  Archive& operator&(std::map<K, V>& m) {
    uint64_t n = m.size();
    *this & n;
    if (m_loading) {
      check_count(n, 1);
      m.clear();
      for (uint64_t i = 0; i < n; ++i) {
        K k{};
        V v{};
        *this & k & v;
        m.emplace(std::move(k), std::move(v));
      }
    } else {
      for (auto& [k, v] : m) {
        K key = k;
        *this & key & v;
      }
    }
    return *this;
  }
  // Classes with a checkpoint(Archive&) member.
  template <class T, std::enable_if_t<std::is_class_v<T>, int> = 0,
            class = decltype(std::declval<T&>().checkpoint(std::declval<Archive&>()))>
  Archive& operator&(T& v) {
    v.checkpoint(*this);
    return *this;
  }
  // A vector of a type without checkpoint(): `each(ar, element)` lists an element's members.
  template <class T, class F>
  void sequence(std::vector<T>& v, F each) {
    uint64_t n = v.size();
    *this & n;
    if (m_loading) {
      check_count(n, 1);
      v.assign(n, T{});
    }
    for (T& x : v) each(*this, x);
  }
  // A value that must equal the one saved (a layout check: column count, slot count...).
  template <class T>
  void expect(T v, const char* what) {
    T saved = v;
    *this & saved;
    if (m_loading && saved != v)
      throw ArchiveError(std::string("the checkpoint does not match this configuration: ") + what + " " +
                         std::to_string(saved) + " in the checkpoint, " + std::to_string(v) + " here");
  }

 private:
  Archive(bool loading, std::string data) : m_loading(loading), m_data(std::move(data)) {}
  // A count read from the file cannot ask for more elements than bytes remain.
  void check_count(uint64_t n, uint64_t min_bytes) const {
    if (n > (m_data.size() - m_pos) / min_bytes)
      throw ArchiveError("the checkpoint is corrupted (a count of " + std::to_string(n) +
                         " exceeds the data left)");
  }
  bool m_loading;
  std::string m_data;
  size_t m_pos = 0;
};

}  // namespace demvp
