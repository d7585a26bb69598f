// The one number parser of every executable's options (docs/robustness.md, "Numbers"): an
// integer is decimal digits with a '-' only where the range allows negatives (no leading zero, so
// nothing reads as octal; no 0x, no '+', no spaces, nothing after it), and a real is a finite decimal number (strtod's form, no
// hex, nan or inf), both whole-string and range-checked; a ConfigError names the option, the
// text and the allowed range. Command-line options take them through integer_value and
// real_value; the keys of a comma-separated spec (--inject-fault) through SpecKeys, which
// refuses a repeated key; --set given twice for one key is last-wins, said by repeated_sets.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace demvp::io {

int64_t parse_integer(const std::string& what, const std::string& text, int64_t lo, int64_t hi);
uint64_t parse_unsigned(const std::string& what, const std::string& text, uint64_t lo, uint64_t hi);
double parse_real(const std::string& what, const std::string& text, double lo, double hi);

// A boost::program_options value read as text and parsed at notify() into *target.
template <class T>
boost::program_options::typed_value<std::string>* integer_value(T* target, int64_t lo, int64_t hi,
                                                                const std::string& option) {
  return boost::program_options::value<std::string>()->notifier([=](const std::string& s) {
    *target = static_cast<T>(parse_integer(option, s, lo, hi));
  });
}
template <class T>
boost::program_options::typed_value<std::string>* unsigned_value(T* target, uint64_t lo, uint64_t hi,
                                                                 const std::string& option) {
  return boost::program_options::value<std::string>()->notifier([=](const std::string& s) {
    *target = static_cast<T>(parse_unsigned(option, s, lo, hi));
  });
}
inline boost::program_options::typed_value<std::string>* real_value(double* target, double lo, double hi,
                                                                    const std::string& option) {
  return boost::program_options::value<std::string>()->notifier([=](const std::string& s) {
    *target = parse_real(option, s, lo, hi);
  });
}

// "key=value,key=value": the keys in order, each once (a repeated key, an empty item or a
// missing '=' is a ConfigError naming `what`).
class SpecKeys {
 public:
  SpecKeys(const std::string& what, const std::string& text);
  bool has(const std::string& key) const { return m_values.count(key) != 0; }
  const std::string& value(const std::string& key) const { return m_values.at(key); }
  const std::vector<std::string>& keys() const { return m_keys; }

 private:
  std::vector<std::string> m_keys;
  std::map<std::string, std::string> m_values;
};

// v printed with a printf format of one double ("%.6g": messages and tables; "%.17g": exact).
std::string format_number(double v, const char* printf_format = "%.6g");

// --set given more than once for one key: the last one wins (as a later line of the file would),
// and each such key gets one line saying so ("--set run.steps given 2 times (3, 5): the last, 5,
// wins"), which dem_platform --print-config shows as comments. Empty when every key is set once.
std::vector<std::string> repeated_sets(const std::vector<std::string>& sets);

}  // namespace demvp::io
