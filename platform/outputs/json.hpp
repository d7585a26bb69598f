// The run reports and the sweep files as JSON: nlohmann::ordered_json (members keep their
// insertion order), printed by dump_json in the project's layout and number format so that
// identical runs give identical files, and read back strictly by parse_json.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace demvp {

using Json = nlohmann::ordered_json;

// Two spaces per level (indent 0: one line), "key": value, and numbers as std::to_chars prints
// them: integers exact, doubles in the shortest form that reads back to the same value
// ("3e+08", "0.0025", "1"), non-finite doubles as null. Ends with a newline.
std::string dump_json(const Json& j, int indent = 2);

// Parses the whole text (trailing whitespace only, at most 64 levels of nesting). False with
// the reason and its place ("parse error at line 3, column 7: ...") on any error.
bool parse_json(const std::string& text, Json& out, std::string& error);
// The same for a file; the error names the file.
bool read_json_file(const std::string& path, Json& out, std::string& error);

// Reading a report back (it may come from disk): a member that is absent, or asked of a value
// that is not an object, reads as null; a null or non-number as 0, a non-string as "".
const Json& field(const Json& j, const std::string& key);
template <class... Keys>
const Json& field(const Json& j, const std::string& key, const std::string& next, const Keys&... rest) {
  return field(field(j, key), next, rest...);
}
double num(const Json& j);       // numbers; true 1, false 0
int64_t integer(const Json& j);  // integers; doubles truncated when they fit in int64, else 0
const std::string& text(const Json& j);
template <class... Keys>
double num(const Json& j, const std::string& key, const Keys&... rest) { return num(field(j, key, rest...)); }
template <class... Keys>
int64_t integer(const Json& j, const std::string& key, const Keys&... rest) {
  return integer(field(j, key, rest...));
}
template <class... Keys>
const std::string& text(const Json& j, const std::string& key, const Keys&... rest) {
  return text(field(j, key, rest...));
}
// j when it is an array (an object), else an empty one: for range loops over read-back values.
const Json& elements(const Json& j);
const Json& members(const Json& j);

}  // namespace demvp
