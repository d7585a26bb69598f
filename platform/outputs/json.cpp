#include "outputs/json.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace demvp {

namespace {

// A string as nlohmann's serializer escapes it; bytes that are not UTF-8 become U+FFFD.
void quote(std::string& out, const Json& s) {
  out += s.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void write(std::string& out, const Json& j, int indent, int depth) {
  if (j.is_number_float()) {
    const double d = j.get<double>();
    if (!std::isfinite(d)) {
      out += "null";
      return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out.append(buf, r.ptr);
    return;
  }
  if (!j.is_structured()) {  // null, boolean, integer, string
    quote(out, j);
    return;
  }
  const bool object = j.is_object();
  if (j.empty()) {
    out += object ? "{}" : "[]";
    return;
  }
  const std::string pad(static_cast<size_t>(indent * (depth + 1)), ' ');
  const char* nl = indent ? "\n" : "";
  out += object ? "{" : "[";
  out += nl;
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += pad;
    if (object) {
      quote(out, Json(it.key()));
      out += indent ? ": " : ":";
    }
    write(out, *it, indent, depth + 1);
    if (++i < j.size()) out += ",";
    out += nl;
  }
  out += std::string(static_cast<size_t>(indent * depth), ' ');
  out += object ? "}" : "]";
}

constexpr int kMaxDepth = 64;

}  // namespace

std::string dump_json(const Json& j, int indent) {
  std::string out;
  write(out, j, indent, 0);
  out += "\n";
  return out;
}

bool parse_json(const std::string& text, Json& out, std::string& error) {
  // nlohmann's parser is iterative; the limit keeps what reads the value from deep recursion.
  auto depth_limit = [](int depth, Json::parse_event_t event, Json&) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
        depth >= kMaxDepth)
      throw std::length_error("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    return true;
  };
  try {
    out = Json::parse(text, depth_limit);
    return true;
  } catch (const Json::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ..."
    const std::string what = e.what();
    const size_t b = what.find("] ");
    error = b == std::string::npos ? what : what.substr(b + 2);
  } catch (const std::length_error& e) {
    error = e.what();
  }
  out = Json();
  return false;
}

bool read_json_file(const std::string& path, Json& out, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error = "cannot read '" + path + "'";
    return false;
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  if (!parse_json(ss.str(), out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

const Json& field(const Json& j, const std::string& key) {
  static const Json null_value;
  if (!j.is_object()) return null_value;
  const auto it = j.find(key);
  return it == j.end() ? null_value : *it;
}

double num(const Json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_boolean()) return j.get<bool>() ? 1.0 : 0.0;
  return 0.0;
}

int64_t integer(const Json& j) {
  if (j.is_number_integer()) return j.get<int64_t>();  // signed and unsigned
  if (j.is_number_float()) {
    const double d = j.get<double>();
    return d > -9.2e18 && d < 9.2e18 ? static_cast<int64_t>(d) : 0;
  }
  return 0;
}

const std::string& text(const Json& j) {
  static const std::string empty;
  return j.is_string() ? j.get_ref<const std::string&>() : empty;
}

const Json& elements(const Json& j) {
  static const Json empty = Json::array();
  return j.is_array() ? j : empty;
}

const Json& members(const Json& j) {
  static const Json empty = Json::object();
  return j.is_object() ? j : empty;
}

}  // namespace demvp
