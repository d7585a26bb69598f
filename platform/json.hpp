// A small ordered JSON value for the run reports (keys keep insertion order, numbers print with
// round-trip precision, so identical runs give identical files).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace demvp {

class Json {
 public:
  enum class Kind { null, boolean, number, integer, string, array, object };
  Json() = default;
  Json(bool b) : m_kind(Kind::boolean), m_bool(b) {}
  Json(double d) : m_kind(Kind::number), m_num(d) {}
  Json(int v) : m_kind(Kind::integer), m_int(v) {}
  Json(int64_t v) : m_kind(Kind::integer), m_int(v) {}
  Json(uint64_t v) : m_kind(Kind::integer), m_int(static_cast<int64_t>(v)) {}
  Json(const char* s) : m_kind(Kind::string), m_str(s) {}
  Json(std::string s) : m_kind(Kind::string), m_str(std::move(s)) {}
  static Json array() { Json j; j.m_kind = Kind::array; return j; }
  static Json object() { Json j; j.m_kind = Kind::object; return j; }

  Json& operator[](const std::string& key);  // object member, created in order
  const Json& at(const std::string& key) const;  // null if absent
  double num() const {
    return m_kind == Kind::integer ? static_cast<double>(m_int)
                                   : m_kind == Kind::boolean ? (m_bool ? 1.0 : 0.0) : m_num;
  }
  int64_t integer() const { return m_kind == Kind::integer ? m_int : static_cast<int64_t>(m_num); }
  const std::string& str() const { return m_str; }
  bool is_null() const { return m_kind == Kind::null; }
  const std::vector<std::pair<std::string, Json>>& members() const { return m_members; }
  const std::vector<Json>& items() const { return m_items; }
  void push(Json v);                         // array element
  std::string dump(int indent = 2) const;

 private:
  void write(std::string& out, int indent, int depth) const;
  Kind m_kind = Kind::null;
  bool m_bool = false;
  double m_num = 0;
  int64_t m_int = 0;
  std::string m_str;
  std::vector<Json> m_items;
  std::vector<std::pair<std::string, Json>> m_members;
};

}  // namespace demvp
