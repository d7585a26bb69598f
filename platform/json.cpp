#include "json.hpp"

#include <charconv>
#include <cmath>

namespace demvp {

Json& Json::operator[](const std::string& key) {
  if (m_kind != Kind::object) { m_kind = Kind::object; m_members.clear(); }
  for (auto& [k, v] : m_members)
    if (k == key) return v;
  m_members.emplace_back(key, Json());
  return m_members.back().second;
}

const Json& Json::at(const std::string& key) const {
  static const Json null_value;
  for (const auto& [k, v] : m_members)
    if (k == key) return v;
  return null_value;
}

void Json::push(Json v) {
  if (m_kind != Kind::array) { m_kind = Kind::array; m_items.clear(); }
  m_items.push_back(std::move(v));
}

static void quote(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void Json::write(std::string& out, int indent, int depth) const {
  const std::string pad(static_cast<size_t>(indent * (depth + 1)), ' ');
  const std::string pad0(static_cast<size_t>(indent * depth), ' ');
  const char* nl = indent ? "\n" : "";
  switch (m_kind) {
    case Kind::null: out += "null"; break;
    case Kind::boolean: out += m_bool ? "true" : "false"; break;
    case Kind::integer: out += std::to_string(m_int); break;
    case Kind::number: {
      if (!std::isfinite(m_num)) { out += "null"; break; }
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof buf, m_num);
      out.append(buf, r.ptr);
      break;
    }
    case Kind::string: quote(out, m_str); break;
    case Kind::array:
      if (m_items.empty()) { out += "[]"; break; }
      out += "[";
      out += nl;
      for (size_t i = 0; i < m_items.size(); ++i) {
        out += pad;
        m_items[i].write(out, indent, depth + 1);
        if (i + 1 < m_items.size()) out += ",";
        out += nl;
      }
      out += pad0 + "]";
      break;
    case Kind::object:
      if (m_members.empty()) { out += "{}"; break; }
      out += "{";
      out += nl;
      for (size_t i = 0; i < m_members.size(); ++i) {
        out += pad;
        quote(out, m_members[i].first);
        out += indent ? ": " : ":";
        m_members[i].second.write(out, indent, depth + 1);
        if (i + 1 < m_members.size()) out += ",";
        out += nl;
      }
      out += pad0 + "}";
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  out += "\n";
  return out;
}

}  // namespace demvp
