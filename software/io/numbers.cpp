#include "io/numbers.hpp"

#include <cstdio>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "config/config.hpp"

namespace demvp::io {

namespace {

std::string real_text(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// A decimal integer's digits (no sign): at most max_digits of them, no leading zero.
bool decimal_digits(const std::string& digits, size_t max_digits) {
  return !digits.empty() && digits.size() <= max_digits &&
         digits.find_first_not_of("0123456789") == std::string::npos && (digits.size() == 1 || digits[0] != '0');
}

// text as an integer of type T in [lo, hi] by strtoll or strtoull (conv), the whole string, or
// the error naming `what`, the text and the range.
template <class T, class Conv>
T parse_decimal(const std::string& what, const std::string& text, bool ok, T lo, T hi, Conv conv) {
  T v = 0;
  if (ok) {
    errno = 0;
    char* end = nullptr;
    v = static_cast<T>(conv(text.c_str(), &end, 10));
    ok = errno == 0 && *end == '\0';
  }
  if (!ok || v < lo || v > hi)
    throw ConfigError(what + " '" + echo_value(text) + "': allowed: " + std::to_string(lo) + " .. " +
                      std::to_string(hi) + " (a decimal integer, no leading zero)");
  return v;
}

}  // namespace

int64_t parse_integer(const std::string& what, const std::string& text, int64_t lo, int64_t hi) {
  const bool neg = !text.empty() && text[0] == '-';
  const bool ok = decimal_digits(neg ? text.substr(1) : text, 19) && (!neg || lo < 0);
  return parse_decimal<int64_t>(what, text, ok, lo, hi, std::strtoll);
}

uint64_t parse_unsigned(const std::string& what, const std::string& text, uint64_t lo, uint64_t hi) {
  return parse_decimal<uint64_t>(what, text, decimal_digits(text, 20), lo, hi, std::strtoull);
}

double parse_real(const std::string& what, const std::string& text, double lo, double hi) {
  // Digits, one '.', an exponent: strtod's decimal form only.
  bool ok = !text.empty() && text.find_first_not_of("0123456789.eE+-") == std::string::npos &&
            text.find_first_of("0123456789") != std::string::npos && text[0] != '+';
  double v = 0;
  if (ok) {
    errno = 0;
    char* end = nullptr;
    v = std::strtod(text.c_str(), &end);
    ok = errno == 0 && *end == '\0' && std::isfinite(v);
  }
  if (!ok || v < lo || v > hi)
    throw ConfigError(what + " '" + echo_value(text) + "': allowed: " + real_text(lo) + " .. " + real_text(hi) +
                      " (a finite decimal number)");
  return v;
}

SpecKeys::SpecKeys(const std::string& what, const std::string& text) {
  std::stringstream in(text);
  std::string item;
  if (text.empty()) throw ConfigError(what + " is empty; allowed: key=value,key=value,...");
  while (std::getline(in, item, ',')) {
    const size_t eq = item.find('=');
    if (item.empty() || eq == std::string::npos || eq == 0)
      throw ConfigError(what + " '" + echo_value(item) + "': allowed: key=value");
    const std::string key = item.substr(0, eq);
    if (m_values.count(key))
      throw ConfigError(what + " " + key + "= is given twice; allowed: each key once");
    m_keys.push_back(key);
    m_values[key] = item.substr(eq + 1);
  }
  if (text.back() == ',') throw ConfigError(what + " ends in ','; allowed: key=value,key=value,...");
}

std::vector<std::string> repeated_sets(const std::vector<std::string>& sets) {
  std::vector<std::string> keys;
  std::map<std::string, std::vector<std::string>> values;
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    std::string key = s.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    const size_t last = key.find_last_not_of(" \t");
    key.erase(last == std::string::npos ? 0 : last + 1);
    if (!values.count(key)) keys.push_back(key);
    values[key].push_back(eq == std::string::npos ? "" : s.substr(eq + 1));
  }
  std::vector<std::string> notes;
  for (const std::string& k : keys) {
    const std::vector<std::string>& v = values[k];
    if (v.size() < 2) continue;
    std::string list;
    for (const std::string& x : v) list += (list.empty() ? "" : ", ") + echo_value(x);
    notes.push_back("--set " + echo_value(k) + " given " + std::to_string(v.size()) + " times (" + list +
                    "): the last, " + echo_value(v.back()) + ", wins");
  }
  return notes;
}

std::string format_number(double v, const char* printf_format) {
  char b[64];
  std::snprintf(b, sizeof b, printf_format, v);
  return b;
}

}  // namespace demvp::io
