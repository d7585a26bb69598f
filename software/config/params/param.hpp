// One declaration per parameter of a parameter struct: its key name in the initialisation file,
// unit, allowed range and description, beside the address of the field in the struct (its
// default is the field's initialiser). Each params header declares its struct and, next to it,
// the table of its parameters; the key table of software/config/config.cpp is made of these
// tables, and from it the parser, the range checks, --print-config and docs/configuration.md.
// Part of the bottom layer: includes nothing of the project.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <type_traits>

namespace demvp {

// Any bad input: names the file, line, key and what is allowed. what() is the whole message.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How a parameter's text is read and written; follows the field's type.
enum class ParamKind {
  i32,             // int field, plain integer in ilo..ihi
  i64,             // int64_t field, plain integer in ilo..ihi
  u64,             // uint64_t field, plain integer (no range: any 64-bit unsigned value)
  f64,             // double field, finite number in lo..hi
  word,            // enum field, one of `words` (space-separated, in enum order)
  number_or_word,  // double field, a number in lo..hi or the word `words`: with a flag the word
                   // sets it (physics.kn = max), without one the word stands for 0
};

// What the key table shows of a parameter: everything but the access to the field.
struct ParamSpec {
  const char* name;  // the key in its section of the initialisation file
  ParamKind kind;
  const char* unit;
  int64_t ilo, ihi;  // integers: inclusive range
  double lo, hi;     // numbers: range, open at an end when *_open
  bool lo_open, hi_open;
  const char* words;
  const char* description;
};

// A parameter of struct S: its spec and its field. Numeric kinds go through addr (the pointee's
// type follows kind); enums through get_word/set_word (no aliasing an enum as int).
template <class S>
struct Param : ParamSpec {
  void* (*addr)(S&);
  bool* (*flag)(S&);  // number_or_word with a flag, else null
  int (*get_word)(const S&);
  void (*set_word)(S&, int);
};

// A number's allowed range, [lo, hi] unless an end is open.
struct Interval {
  double lo, hi;
  bool lo_open, hi_open;
};

// The declarations of the params headers: param::integer<&S::field>(name, unit, lo, hi, text) and
// the like, the field's type checked against the kind.
namespace param {

constexpr Interval closed(double lo, double hi) { return {lo, hi, false, false}; }     // [lo, hi]
constexpr Interval left_open(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
constexpr Interval right_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
constexpr Interval open(double lo, double hi) { return {lo, hi, true, true}; }         // (lo, hi)

namespace detail {
template <class M>
struct member;
template <class S, class T>
struct member<T S::*> {
  using object = S;
  using value = T;
};
template <auto M>
using object_t = typename member<decltype(M)>::object;
template <auto M>
using value_t = typename member<decltype(M)>::value;

template <auto M>
void* addr(object_t<M>& s) {
  return &(s.*M);
}
template <auto M>
bool* flag(object_t<M>& s) {
  return &(s.*M);
}
template <auto M>
int get_word(const object_t<M>& s) {
  return static_cast<int>(s.*M);
}
template <auto M>
void set_word(object_t<M>& s, int v) {
  s.*M = static_cast<value_t<M>>(v);
}

// A parameter read through its address (and a flag, for number_or_word with one).
template <auto M>
constexpr Param<object_t<M>> numeric(ParamSpec spec, bool* (*flag)(object_t<M>&) = nullptr) {
  return {spec, &addr<M>, flag, nullptr, nullptr};
}
constexpr ParamSpec number_spec(const char* name, ParamKind kind, const char* unit, Interval r,
                                const char* words, const char* description) {
  return {name, kind, unit, 0, 0, r.lo, r.hi, r.lo_open, r.hi_open, words, description};
}
}  // namespace detail

// An int or int64_t field: a plain integer in lo..hi.
template <auto M>
constexpr Param<detail::object_t<M>> integer(const char* name, const char* unit, int64_t lo,
                                             int64_t hi, const char* description) {
  using T = detail::value_t<M>;
  static_assert(std::is_same_v<T, int> || std::is_same_v<T, int64_t>, "an int or int64_t field");
  const ParamKind kind = std::is_same_v<T, int> ? ParamKind::i32 : ParamKind::i64;
  return detail::numeric<M>({name, kind, unit, lo, hi, 0, 0, false, false, nullptr, description});
}

// A uint64_t field: any 64-bit unsigned integer.
template <auto M>
constexpr Param<detail::object_t<M>> any_uint64(const char* name, const char* unit,
                                                const char* description) {
  static_assert(std::is_same_v<detail::value_t<M>, uint64_t>, "a uint64_t field");
  return detail::numeric<M>(
      {name, ParamKind::u64, unit, 0, 0, 0, 0, false, false, nullptr, description});
}

// A double field: a finite number in `range`.
template <auto M>
constexpr Param<detail::object_t<M>> number(const char* name, const char* unit, Interval range,
                                            const char* description) {
  static_assert(std::is_same_v<detail::value_t<M>, double>, "a double field");
  return detail::numeric<M>(
      detail::number_spec(name, ParamKind::f64, unit, range, nullptr, description));
}

// A double field M and a bool field F: a number in `range` (F false) or the word (F true, M 0).
template <auto M, auto F>
constexpr Param<detail::object_t<M>> number_or_flag(const char* name, const char* word,
                                                    const char* unit, Interval range,
                                                    const char* description) {
  static_assert(std::is_same_v<detail::value_t<M>, double>, "a double field");
  static_assert(std::is_same_v<detail::value_t<F>, bool>, "a bool flag");
  static_assert(std::is_same_v<detail::object_t<F>, detail::object_t<M>>, "a flag of its struct");
  return detail::numeric<M>(
      detail::number_spec(name, ParamKind::number_or_word, unit, range, word, description),
      &detail::flag<F>);
}

// A double field: a number in `range`, or the word, which stands for 0 (outside the range).
template <auto M>
constexpr Param<detail::object_t<M>> number_or_zero(const char* name, const char* word,
                                                    const char* unit, Interval range,
                                                    const char* description) {
  static_assert(std::is_same_v<detail::value_t<M>, double>, "a double field");
  return detail::numeric<M>(
      detail::number_spec(name, ParamKind::number_or_word, unit, range, word, description));
}

// An enum field: one of `words`, the enum's values in order.
template <auto M>
constexpr Param<detail::object_t<M>> word(const char* name, const char* words,
                                          const char* description) {
  static_assert(std::is_enum_v<detail::value_t<M>>, "an enum field");
  return {{name, ParamKind::word, "", 0, 0, 0, 0, false, false, words, description},
          nullptr,
          nullptr,
          &detail::get_word<M>,
          &detail::set_word<M>};
}

}  // namespace param
}  // namespace demvp
