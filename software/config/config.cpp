// The initialisation file: one key table, made of the params headers' declarations
// (config/params/*.hpp), drives the parser, the range checks, print_config and
// docs/configuration.md (tools/gen_config_doc.cpp), so they cannot drift apart.
#include "config/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "config/record_layout.hpp"

namespace demvp {
namespace {

// ---------------------------------------------------------------------------------------------
// The key table
// ---------------------------------------------------------------------------------------------

using Kind = ParamKind;

// One key of the file: a parameter of one section's struct (config/params/*.hpp), reached from
// the whole configuration.
struct Key : ParamSpec {
  const char* section = nullptr;
  std::function<void*(Config&)> addr;
  std::function<bool*(Config&)> flag;
  std::function<int(const Config&)> get_word;
  std::function<void(Config&, int)> set_word;

  std::string full() const { return std::string(section) + "." + name; }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// The keys of [section], in the order of its params table: the parameters of cfg.*member.
template <class S, size_t N>
void add_section(std::vector<Key>& table, const char* section, S Config::*member,
                 const Param<S> (&params)[N]) {
  for (const Param<S>& p : params) {
    Key k;
    static_cast<ParamSpec&>(k) = p;
    k.section = section;
    if (p.addr) k.addr = [member, f = p.addr](Config& c) { return f(c.*member); };
    if (p.flag) k.flag = [member, f = p.flag](Config& c) { return f(c.*member); };
    if (p.get_word) k.get_word = [member, f = p.get_word](const Config& c) { return f(c.*member); };
    if (p.set_word) k.set_word = [member, f = p.set_word](Config& c, int v) { f(c.*member, v); };
    table.push_back(std::move(k));
  }
}

// The sections in the file's order, each its params table.
const std::vector<Key>& keys() {
  static const std::vector<Key> table = [] {
    std::vector<Key> t;
    add_section(t, "scenario", &Config::scenario, kScenarioParams);
    add_section(t, "physics", &Config::physics, kPhysicsParams);
    add_section(t, "fpga", &Config::fpga, kFpgaParams);
    add_section(t, "sram", &Config::sram, kSramParams);
    add_section(t, "pci", &Config::pci, kPciParams);
    add_section(t, "platform", &Config::platform, kPlatformParams);
    add_section(t, "host", &Config::host, kHostParams);
    add_section(t, "run", &Config::run, kRunParams);
    return t;
  }();
  return table;
}

// The section names, in the key table's order.
const std::vector<std::string>& sections() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Key& k : keys())
      if (n.empty() || n.back() != k.section) n.push_back(k.section);
    return n;
  }();
  return names;
}

std::vector<std::string> split_words(const char* words) {
  std::vector<std::string> out;
  std::istringstream in(words ? words : "");
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Formatting
// ---------------------------------------------------------------------------------------------

// Shortest text that reads back to exactly the same double. Fixed notation unless it is more
// than three characters longer than the scientific one (30000000, 0.000002, but 1e+12).
std::string format_double(double v) {
  char g[64], f[400];
  auto rg = std::to_chars(g, g + sizeof g, v);
  auto rf = std::to_chars(f, f + sizeof f, v, std::chars_format::fixed);
  if (rf.ec == std::errc() && rf.ptr - f <= (rg.ptr - g) + 3) return std::string(f, rf.ptr);
  return std::string(g, rg.ptr);
}

std::string number_range(const Key& k) {
  std::string s = "number in ";
  s += k.lo_open ? "(" : "[";
  s += k.lo == -kInf ? "-inf" : format_double(k.lo);
  s += ", ";
  s += k.hi == kInf ? "inf" : format_double(k.hi);
  s += k.hi_open ? ")" : "]";
  return s;
}

std::string allowed(const Key& k) {
  switch (k.kind) {
    case Kind::i32:
    case Kind::i64:
      return "integer " + std::to_string(k.ilo) + ".." + std::to_string(k.ihi);
    case Kind::u64:
      return "integer 0.." + std::to_string(std::numeric_limits<uint64_t>::max());
    case Kind::f64:
      return number_range(k);
    case Kind::word: {
      std::string s = "one of ";
      auto w = split_words(k.words);
      for (size_t i = 0; i < w.size(); ++i) s += (i ? ", " : "") + w[i];
      return s;
    }
    case Kind::number_or_word:
      return std::string(k.words) + " or " + number_range(k);
  }
  return "";
}

std::string format_value(const Key& k, const Config& cfg) {
  Config& c = const_cast<Config&>(cfg);  // accessors are shared with the setters; read only here
  switch (k.kind) {
    case Kind::i32: return std::to_string(*static_cast<int*>(k.addr(c)));
    case Kind::i64: return std::to_string(*static_cast<int64_t*>(k.addr(c)));
    case Kind::u64: return std::to_string(*static_cast<uint64_t*>(k.addr(c)));
    case Kind::f64: return format_double(*static_cast<double*>(k.addr(c)));
    case Kind::word: {
      auto w = split_words(k.words);
      int v = k.get_word(cfg);
      return v >= 0 && v < static_cast<int>(w.size()) ? w[v] : std::to_string(v);
    }
    case Kind::number_or_word: {
      const double v = *static_cast<double*>(k.addr(c));
      return (k.flag ? *k.flag(c) : v == 0) ? std::string(k.words) : format_double(v);
    }
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Parsing of one value
// ---------------------------------------------------------------------------------------------

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

bool parse_integer_text(std::string_view v, bool allow_negative, int64_t* i, uint64_t* u,
                        bool* too_big) {
  *too_big = false;
  if (v.empty()) return false;
  std::string_view digits = v;
  bool neg = false;
  if (digits[0] == '+' || digits[0] == '-') {
    neg = digits[0] == '-';
    digits.remove_prefix(1);
  }
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(),
                                     [](char ch) { return ch >= '0' && ch <= '9'; }))
    return false;
  if (neg && !allow_negative) {
    // still an integer, but negative: report as out of range rather than "not an integer"
    *too_big = true;
    return true;
  }
  std::string_view text = neg ? v : digits;
  if (u) {
    auto r = std::from_chars(text.data(), text.data() + text.size(), *u);
    if (r.ec == std::errc::result_out_of_range) *too_big = true;
    return true;
  }
  auto r = std::from_chars(text.data(), text.data() + text.size(), *i);
  if (r.ec == std::errc::result_out_of_range) *too_big = true;
  return true;
}

// Returns false when the text is not a finite number; *out_of_double when it overflows double.
bool parse_number_text(std::string_view v, double* out, bool* out_of_double) {
  *out_of_double = false;
  if (v.empty()) return false;
  std::string_view t = v;
  if (t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  // from_chars accepts "inf", "nan" and friends: a number must start with a digit, '.', or '-'.
  char c0 = t[0] == '-' && t.size() > 1 ? t[1] : t[0];
  if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) return false;
  auto r = std::from_chars(t.data(), t.data() + t.size(), *out, std::chars_format::general);
  if (r.ptr != t.data() + t.size()) return false;
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars also reports underflow as out of range: treat tiny values as their rounding.
    *out_of_double = true;
    return true;
  }
  if (r.ec != std::errc()) return false;
  return std::isfinite(*out);
}

bool in_range(const Key& k, double v) {
  if (k.lo_open ? !(v > k.lo) : !(v >= k.lo)) return false;
  if (k.hi_open ? !(v < k.hi) : !(v <= k.hi)) return false;
  return true;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw ConfigError(where + ": " + what);
}

void set_value(const Key& k, Config& cfg, std::string_view raw, const std::string& where) {
  const std::string v(trim(raw));
  const std::string head = "key '" + k.full() + "' = " + echo_value(v);
  const std::string tail = "; allowed: " + allowed(k);
  if (v.empty()) fail(where, "key '" + k.full() + "' has no value" + tail);
  switch (k.kind) {
    case Kind::i32:
    case Kind::i64: {
      int64_t x = 0;
      bool too_big = false;
      if (!parse_integer_text(v, true, &x, nullptr, &too_big))
        fail(where, head + " is not an integer (plain digits only, no fraction or exponent)" +
                        tail);
      if (too_big || x < k.ilo || x > k.ihi) fail(where, head + " is out of range" + tail);
      if (k.kind == Kind::i32)
        *static_cast<int*>(k.addr(cfg)) = static_cast<int>(x);
      else
        *static_cast<int64_t*>(k.addr(cfg)) = x;
      return;
    }
    case Kind::u64: {
      uint64_t x = 0;
      bool too_big = false;
      if (!parse_integer_text(v, false, nullptr, &x, &too_big))
        fail(where, head + " is not an integer (plain digits only, no fraction or exponent)" +
                        tail);
      if (too_big) fail(where, head + " is out of range" + tail);
      *static_cast<uint64_t*>(k.addr(cfg)) = x;
      return;
    }
    case Kind::word: {
      auto w = split_words(k.words);
      for (size_t i = 0; i < w.size(); ++i)
        if (w[i] == v) {
          k.set_word(cfg, static_cast<int>(i));
          return;
        }
      fail(where, head + " is not a known word" + tail);
    }
    case Kind::f64:
    case Kind::number_or_word: {
      if (k.kind != Kind::f64 && v == k.words) {
        *static_cast<double*>(k.addr(cfg)) = 0;
        if (k.flag) *k.flag(cfg) = true;
        return;
      }
      double x = 0;
      bool out_of_double = false;
      if (!parse_number_text(v, &x, &out_of_double))
        fail(where, head + " is not a finite number" + tail);
      if (out_of_double || !in_range(k, x)) fail(where, head + " is out of range" + tail);
      *static_cast<double*>(k.addr(cfg)) = x;
      if (k.flag) *k.flag(cfg) = false;
      return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Key lookup with suggestions
// ---------------------------------------------------------------------------------------------

}  // namespace

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

const Key* find_key(const std::string& section, const std::string& name) {
  for (const Key& k : keys())
    if (section == k.section && name == k.name) return &k;
  return nullptr;
}

bool is_section(const std::string& s) {
  const auto& all = sections();
  return std::find(all.begin(), all.end(), s) != all.end();
}

// " (did you mean 'fpga.ccus'?)" when a key is near: the same short name in another section, or a
// full name within a small edit distance.
std::string suggest_key(const std::string& section, const std::string& name) {
  const std::string full = section + "." + name;
  for (const Key& k : keys())
    if (name == k.name) return " (did you mean '" + k.full() + "'?)";
  const Key* best = nullptr;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const Key& k : keys()) {
    size_t d = std::min(edit_distance(full, k.full()), edit_distance(name, k.name));
    if (d < best_d) best_d = d, best = &k;
  }
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  if (best && best_d <= limit) return " (did you mean '" + best->full() + "'?)";
  return "";
}

std::string suggest_section(const std::string& section) {
  const std::string* best = nullptr;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const std::string& s : sections()) {
    size_t d = edit_distance(section, s);
    if (d < best_d) best_d = d, best = &s;
  }
  if (best && best_d <= std::max<size_t>(2, section.size() / 3))
    return " (did you mean '[" + *best + "]'?)";
  return "";
}

std::string section_list() {
  std::string s;
  for (const std::string& sec : sections()) s += (s.empty() ? "" : ", ") + sec;
  return s;
}

const Key& lookup(const std::string& section, const std::string& name, const std::string& where) {
  if (!is_section(section))
    fail(where, "unknown section '" + echo_value(section) + "' in key '" +
                    echo_value(section + "." + name) + "'" +
                    suggest_key(section, name) + "; sections: " + section_list());
  const Key* k = find_key(section, name);
  if (!k) {
    std::string hint = suggest_key(section, name);
    if (hint.empty()) {
      hint = "; keys of [" + section + "]:";
      for (const Key& other : keys())
        if (section == other.section) hint += std::string(" ") + other.name;
    }
    fail(where, "unknown key '" + echo_value(section + "." + name) + "'" + hint);
  }
  return *k;
}

std::string strip_comment(std::string_view line) {
  size_t p = line.find_first_of("#;");
  if (p != std::string_view::npos) line = line.substr(0, p);
  return std::string(trim(line));
}

// A file read for a configuration: its identity (a base chain's cycle check compares these, so
// two spellings of one file are one file) and its path as the messages name it.
struct FileId {
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
};

// The files of one chain of bases (docs/configuration.md, "Base files"), the including file
// counted: configs/whatif-clocks300-ddr.ini -> whatif-clocks300.ini -> benchmark.ini is three.
constexpr size_t kMaxBaseChain = 8;

// The whole text of an initialisation file. A regular file only: opened without blocking (a FIFO
// with no writer would wait forever), then refused unless it is one (docs/robustness.md, "Inputs").
std::string read_config_file(const std::string& path, FileId* id) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ConfigError("cannot open '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ConfigError("cannot read '" + path + "': not a regular file (a FIFO, device, socket or directory is "
                      "never read); allowed: an initialisation file");
  }
  id->dev = st.st_dev;
  id->ino = st.st_ino;
  id->path = path;
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "rb");
  if (!f) {
    ::close(fd);
    throw ConfigError("cannot open '" + path + "': " + std::strerror(errno));
  }
  std::string text;
  constexpr size_t kMaxBytes = 16u << 20;  // an initialisation file, not a data set
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > kMaxBytes) {
      std::fclose(f);
      throw ConfigError("cannot read '" + path + "': larger than 16 MiB");
    }
  }
  if (std::ferror(f)) {
    int e = errno;
    std::fclose(f);
    throw ConfigError("cannot read '" + path + "': " + std::strerror(e));
  }
  std::fclose(f);
  return text;
}

// Text for a message: control bytes escaped (\xNN); cut at `max` characters with "...".
std::string escaped(const std::string& text, size_t max) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max) {
      out += "...";
      break;
    }
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if (ch < 0x20 || ch == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

// "a.ini -> b.ini -> c.ini", each path whole, control bytes escaped.
std::string chain_text(const std::vector<FileId>& chain, const std::string& next) {
  std::string s;
  for (const FileId& f : chain) s += f.path + " -> ";
  return escaped(s + next, std::string::npos);
}

// A base's path: as written when absolute, else relative to the directory of the file naming it.
std::string base_path(const std::string& including, const std::string& base) {
  if (!base.empty() && base.front() == '/') return base;
  const size_t slash = including.find_last_of('/');
  return slash == std::string::npos ? base : including.substr(0, slash + 1) + base;
}

// Reads one file's text over cfg: its base first (a `base = FILE` line before the first
// [section]), then its own keys in order, each recorded in cfg.origin as name:LINE. chain holds
// the files being read, outermost first (null for text that is no file: no base allowed).
void parse_into(const std::string& text, const std::string& name, Config& cfg,
                std::vector<FileId>* chain) {
  std::string section;
  std::map<std::string, size_t> seen;  // full key -> line it was set on
  size_t base_line = 0;                // line of this file's base, 0: none
  size_t line_no = 0;
  size_t pos = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // UTF-8 byte order mark
  while (pos <= text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view raw(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const std::string where = name + ":" + std::to_string(line_no);
    const std::string line = strip_comment(raw);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']')
        fail(where, "section header '" + echo_value(line) + "' is missing its closing ']'");
      std::string sec(trim(std::string_view(line).substr(1, line.size() - 2)));
      if (!is_section(sec))
        fail(where, "unknown section '[" + echo_value(sec) + "]'" + suggest_section(sec) +
                        "; sections: " + section_list());
      section = sec;
      continue;
    }
    size_t eq = line.find('=');
    if (eq == std::string::npos)
      fail(where, "line '" + echo_value(line) + "' is not 'key = value' or '[section]'");
    std::string key(trim(std::string_view(line).substr(0, eq)));
    std::string value(trim(std::string_view(line).substr(eq + 1)));
    if (key.empty()) fail(where, "line '" + echo_value(line) + "' has no key before '='");
    if (key.find_first_of(" \t") != std::string::npos)
      fail(where, "line '" + echo_value(line) + "' is not 'key = value' (key contains a space)");
    if (key == "base") {
      if (!section.empty())
        fail(where, "'base = FILE' inside [" + section + "]; allowed: before the first [section] "
                    "(the base is read first, then this file's keys override it)");
      if (base_line)
        fail(where, "a second 'base' (the first is on line " + std::to_string(base_line) +
                        "); allowed: one base file per file (a base may name its own base)");
      if (!chain)
        fail(where, "'base = " + echo_value(value) + "' in text that is no file; allowed: in an "
                    "initialisation file, naming a file relative to its directory");
      if (value.empty())
        fail(where, "'base' has no file; allowed: base = FILE, relative to this file's directory");
      base_line = line_no;
      const std::string path = base_path(name, value);
      if (chain->size() >= kMaxBaseChain)
        fail(where, "base '" + echo_value(value) + "' would make a chain of " +
                        std::to_string(chain->size() + 1) + " files (" +
                        chain_text(*chain, path) + "); allowed: at most " +
                        std::to_string(kMaxBaseChain));
      FileId id;
      std::string base_text;
      try {
        base_text = read_config_file(path, &id);
      } catch (const ConfigError& e) {
        fail(where, "base '" + echo_value(value) + "': " + e.what());
      }
      for (const FileId& f : *chain)
        if (f.dev == id.dev && f.ino == id.ino)
          fail(where, "base '" + echo_value(value) + "' is a cycle (" +
                          chain_text(*chain, path) +
                          "); allowed: a base that does not lead back to this file");
      chain->push_back(id);
      try {
        parse_into(base_text, path, cfg, chain);
      } catch (const ConfigError& e) {
        throw ConfigError(std::string(e.what()) + " (in the base named at " + where + ")");
      }
      chain->pop_back();
      continue;
    }
    if (section.empty())
      fail(where, "key '" + echo_value(key) + "' appears before any [section]" + suggest_key("", key));
    const Key& k = lookup(section, key, where);
    auto [it, fresh] = seen.emplace(k.full(), line_no);
    if (!fresh)
      fail(where, "duplicate key '" + k.full() + "' (already set on line " +
                      std::to_string(it->second) + ")");
    set_value(k, cfg, value, where);
    cfg.origin[k.full()] = where;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public interface
// ---------------------------------------------------------------------------------------------

Config load_config_file(const std::string& path) {
  std::vector<FileId> chain(1);
  const std::string text = read_config_file(path, &chain.front());
  Config cfg;
  cfg.source = path;
  parse_into(text, path, cfg, &chain);
  return cfg;
}

Config parse_config_text(const std::string& text, const std::string& name) {
  Config cfg;
  cfg.source = name;
  parse_into(text, name, cfg, nullptr);
  return cfg;
}

void apply_override(Config& cfg, const std::string& assignment) {
  const std::string where = "--set '" + echo_value(assignment) + "'";
  size_t eq = assignment.find('=');
  if (eq == std::string::npos) fail(where, "expected 'section.key=value'");
  std::string lhs(trim(std::string_view(assignment).substr(0, eq)));
  if (lhs.find('.') == std::string::npos)
    fail(where, "key '" + echo_value(lhs) + "' has no section; expected 'section.key=value'" +
                    suggest_key("", lhs));
  set_key(cfg, lhs, assignment.substr(eq + 1), where);
}

std::vector<std::string> config_keys() {
  std::vector<std::string> out;
  for (const Key& k : keys()) out.push_back(k.full());
  return out;
}

std::string key_value(const Config& cfg, const std::string& key) {
  const size_t dot = key.find('.');
  if (dot == std::string::npos)
    fail("key '" + echo_value(key) + "'", "no section; allowed: section.key" + suggest_key("", key));
  return format_value(lookup(key.substr(0, dot), key.substr(dot + 1), "key '" + echo_value(key) + "'"), cfg);
}

void set_key(Config& cfg, const std::string& key, const std::string& value, const std::string& where) {
  const size_t dot = key.find('.');
  if (dot == std::string::npos)
    fail(where, "key '" + echo_value(key) + "' has no section; allowed: section.key" + suggest_key("", key));
  const Key& k = lookup(key.substr(0, dot), key.substr(dot + 1), where);
  Config tmp = cfg;  // strong guarantee: cfg unchanged on error
  set_value(k, tmp, value, where);
  tmp.origin[k.full()] = where;
  cfg = tmp;
}

std::string echo_value(const std::string& text) { return escaped(text, 80); }

double max_stiffness(const Config& cfg) {
  const double d = 2 * cfg.physics.radius;
  const double q = cfg.fpga.min_step_lsb;
  const double lsb = d * std::ldexp(1.0, -cfg.fpga.pos_frac_bits);
  const double s = cfg.scenario.speed * cfg.physics.dt_fraction / (q * lsb);
  return cfg.physics.mass * s * s;
}

namespace {

// The cross-key checks of validate(), one group per function, in the order validate() runs
// them: the first failed check is the error.
class CrossKeyChecks {
 public:
  explicit CrossKeyChecks(const Config& c) : c(c), f(c.fpga), ph(c.physics) {}

  // A cross-key error names where each key it mentions was set (file:line, --set, checkpoint),
  // unless the message already says so ("key (origin)").
  [[noreturn]] void bad(const std::string& what) const {
    std::string set_at;
    for (const auto& [key, at] : c.origin) {
      bool mentioned = false, annotated = false;
      for (size_t p = what.find(key); p != std::string::npos; p = what.find(key, p + 1)) {
        const size_t end = p + key.size();
        const bool whole = (p == 0 || !(std::isalnum(static_cast<unsigned char>(what[p - 1])) ||
                                        what[p - 1] == '_' || what[p - 1] == '.')) &&
                           (end == what.size() || !(std::isalnum(static_cast<unsigned char>(what[end])) ||
                                                    what[end] == '_'));
        if (!whole) continue;
        mentioned = true;
        annotated |= what.compare(end, 2, " (") == 0;
      }
      if (mentioned && !annotated) set_at += (set_at.empty() ? "" : ", ") + key + " at " + at;
    }
    fail(c.source, what + (set_at.empty() ? "" : " [" + set_at + "]"));
  }
  // "key (origin)": where the key's value came from, for the messages that name it themselves.
  std::string from(const char* key) const {
    auto it = c.origin.find(key);
    return std::string(key) + (it == c.origin.end() ? " (default)" : " (" + it->second + ")");
  }
  std::string from_list(std::initializer_list<const char*> ks) const {
    std::string out;
    for (const char* k : ks) out += (out.empty() ? "" : ", ") + from(k);
    return out;
  }

  void column_thresholds_and_words() const;
  void domain_fits_words_and_sram() const;
  void particles_fit_domain() const;
  void column_fits_position_word() const;
  void time_step();
  void float_reference_constants() const;
  void formats_hold_scenario() const;
  void dashpots() const;
  void stiffness_within_datapath() const;

 private:
  const Config& c;
  const FpgaConfig& f;
  const PhysicsConfig& ph;
  // Resolved by time_step() for the checks after it.
  double kn_limit = 0, kn = 0, dt = 0;
  // |y| < 2^(word_bits-1-pos_frac_bits) diameters: the signed position word's half range.
  double y_limit() const { return std::ldexp(1.0, f.word_bits - 1 - f.pos_frac_bits); }
  double gravity() const {
    return ph.gravity_is_auto ? (c.scenario.kind == ScenarioKind::deposit ? 9.81 : 0.0) : ph.gravity;
  }
};

// Column thresholds, fixed-point formats, the SRAM word.
void CrossKeyChecks::column_thresholds_and_words() const {
  // Column thresholds.
  if (!(f.col_low < f.col_high))
    bad("fpga.col_low = " + std::to_string(f.col_low) + " must be < fpga.col_high = " +
        std::to_string(f.col_high));
  if (!(f.col_high <= f.bram_capacity))
    bad("fpga.col_high = " + std::to_string(f.col_high) + " must be <= fpga.bram_capacity = " +
        std::to_string(f.bram_capacity) + " (a column slot holds at most that many particles)");
  if (f.col_target < f.col_low || f.col_target > f.col_high)
    bad("fpga.col_target = " + std::to_string(f.col_target) + " must lie in fpga.col_low.." +
        "fpga.col_high = " + std::to_string(f.col_low) + ".." + std::to_string(f.col_high));
  // Fixed-point formats.
  if (!(f.pos_frac_bits < f.word_bits))
    bad("fpga.pos_frac_bits = " + std::to_string(f.pos_frac_bits) +
        " must be < fpga.word_bits = " + std::to_string(f.word_bits));
  // Velocities may carry more fraction bits than the word has (Q-1.16 is the default: |v| < 1/2
  // diameter per step), but not so many that the largest velocity is below 2^-9 d per step.
  if (!(f.vel_frac_bits <= f.word_bits + 8))
    bad("fpga.vel_frac_bits = " + std::to_string(f.vel_frac_bits) +
        " must be <= fpga.word_bits + 8 = " + std::to_string(f.word_bits + 8) +
        " (the largest velocity, 2^(fpga.word_bits-1-fpga.vel_frac_bits) diameters per step, "
        "would be below 2^-9)");
  if (c.sram.word_bits % 8 != 0)
    bad("sram.word_bits = " + std::to_string(c.sram.word_bits) + " must be a multiple of 8");
}

// The domain's height in the position word, and the particles in the boards' SRAM.
void CrossKeyChecks::domain_fits_words_and_sram() const {
  // y is stored relative to the domain's mid-height in a signed word of word_bits bits with
  // pos_frac_bits fraction bits (in diameters): |y| < 2^(word_bits-1-pos_frac_bits).
  const double y_limit = this->y_limit();
  if (!(c.scenario.height / 2 < y_limit))
    bad("scenario.height = " + format_double(c.scenario.height) +
        " diameters does not fit the signed position word: y is stored relative to the "
        "domain's mid-height, so scenario.height/2 must be < 2^(fpga.word_bits-1-"
        "fpga.pos_frac_bits) = 2^(" +
        std::to_string(f.word_bits) + "-1-" + std::to_string(f.pos_frac_bits) +
        ") = " + format_double(y_limit) + " diameters; allowed: scenario.height < " +
        format_double(2 * y_limit));
  // The record layout and the slot policy (docs/record-layout.md, docs/hardware-rules.md).
  if (f.slot_policy == SlotPolicy::sector && f.slots != 6)
    bad("fpga.slot_policy = sector has six direction sectors of 60 degrees, one slot each; "
        "allowed with fpga.slots = 6 only (here " + std::to_string(f.slots) +
        "); fpga.slot_policy = first or nearest for other slot counts");
  if (f.record_layout == RecordLayout::paper && f.slot_policy != SlotPolicy::sector)
    bad("fpga.record_layout = paper keeps a contact's shear force by its direction sector, not "
        "by the neighbour's id; allowed with fpga.slot_policy = sector only (here " +
        std::string(f.slot_policy == SlotPolicy::first ? "first" : "nearest") +
        "); fpga.record_layout = full for the others");
  const uint64_t paper_ids = uint64_t{1} << kPaperIdBits;
  if (f.record_layout == RecordLayout::paper && static_cast<uint64_t>(c.scenario.particles) > paper_ids)
    bad("scenario.particles = " + std::to_string(c.scenario.particles) +
        " with fpga.record_layout = paper, whose particle id has " + std::to_string(kPaperIdBits) +
        " bits; allowed: scenario.particles <= " + std::to_string(paper_ids) +
        ", or fpga.record_layout = full");
  // Whether the particles could fit the boards' SRAM: each column takes an area of
  // fpga.bram_capacity records, two areas per board hold the neighbours' edge columns (Eq. 9),
  // and the host lays out a column per fpga.col_target particles. The boards check their
  // actual column counts when they are built.
  int rb = 0;
  try {
    rb = sram_record_bytes(c);
  } catch (const std::invalid_argument& e) {
    bad(std::string("fpga.record_layout = ") + to_string(f.record_layout) + ": " + e.what());
  }
  const int64_t area = static_cast<int64_t>(f.bram_capacity) * rb;
  const int64_t per_bank = c.sram.bank_bytes / area;
  const int64_t areas = per_bank * c.sram.banks;
  const int64_t columns = std::max<int64_t>(0, areas - 2) * c.platform.boards;
  int64_t need = (c.scenario.particles + f.col_target - 1) / f.col_target;
  int64_t per_column = f.col_target;  // particles the host lays out a column
  if (c.scenario.kind == ScenarioKind::implosion && c.scenario.spacing > 0) {
    // The host's layout of a lattice: whole lattice columns, floor(col_target / rows) a column.
    const double rows = std::min(std::floor(c.scenario.height / c.scenario.spacing),
                                 static_cast<double>(c.scenario.particles));
    if (rows >= 1) {
      const double lattice_cols = std::ceil(static_cast<double>(c.scenario.particles) / rows);
      const double per = std::max(1.0, std::floor(f.col_target / rows));
      need = static_cast<int64_t>(std::ceil(lattice_cols / per));
      per_column = static_cast<int64_t>(per * rows);
    }
  }
  if (need > columns)
    bad("scenario.particles = " + std::to_string(c.scenario.particles) +
        " need about " + std::to_string(need) + " columns at fpga.col_target = " +
        std::to_string(f.col_target) + " particles, but the SRAM holds " + std::to_string(columns) +
        " (per board sram.banks * floor(sram.bank_bytes / (fpga.bram_capacity * " +
        std::to_string(rb) + " bytes of the " + to_string(f.record_layout) +
        " record)) - 2 = " + std::to_string(c.sram.banks) + " * " + std::to_string(per_bank) +
        " - 2 column areas, Eq. 9), so about " + std::to_string(columns * per_column) +
        " particles fit; allowed: more platform.boards, a larger sram.bank_bytes or "
        "fpga.col_target, or fewer scenario.particles");
}

// The particles must fit the domain.
void CrossKeyChecks::particles_fit_domain() const {
  switch (c.scenario.kind) {
    case ScenarioKind::implosion:
      if (std::floor(c.scenario.height / c.scenario.spacing) < 1)
        bad("scenario.height = " + format_double(c.scenario.height) +
            " diameters is less than one lattice row of scenario.spacing = " +
            format_double(c.scenario.spacing) + " diameters");
      break;
    case ScenarioKind::random:
    case ScenarioKind::deposit:
      if (!(c.scenario.packing < 0.8))
        bad("scenario.packing = " + format_double(c.scenario.packing) +
            " is too dense for a random " +
            (c.scenario.kind == ScenarioKind::random ? "" : "deposit ") +
            "packing; allowed: scenario.packing < 0.8");
      if (c.scenario.height < 1)
        bad("scenario.height = " + format_double(c.scenario.height) + " is less than one diameter");
      break;
  }
}

// A column is about fpga.col_target particles wide, and x is stored relative to the column's
// left boundary in the same signed position word as y: a domain so low (or so sparse) that
// such a column is wider than the word cannot be held; its particles would saturate at load.
void CrossKeyChecks::column_fits_position_word() const {
  const double y_limit = this->y_limit();
  const ScenarioConfig& s = c.scenario;
  double width_d = 0, column_d = 0;  // domain and expected column width, diameters
  if (s.kind == ScenarioKind::implosion) {
    const double rows = std::min(std::floor(s.height / s.spacing), static_cast<double>(s.particles));
    const double lattice_cols = std::ceil(static_cast<double>(s.particles) / rows);
    width_d = lattice_cols * s.spacing;
    column_d = std::min(lattice_cols, std::max(1.0, std::floor(f.col_target / rows))) * s.spacing;
  } else {
    const double kPi = 3.14159265358979323846;
    width_d = static_cast<double>(s.particles) * kPi / (4 * s.packing * s.height);
    if (!std::isfinite(width_d) || !(width_d >= 1))
      bad("scenario.particles = " + std::to_string(s.particles) + " at scenario.packing = " +
          format_double(s.packing) + " in scenario.height = " + format_double(s.height) +
          " diameters give a box " + format_double(width_d) +
          " diameters wide; allowed: a finite "
          "width of at least one diameter (particles * pi / (4 * packing * height) >= 1)");
    column_d = std::min(width_d, f.col_target * kPi / (4 * s.packing * s.height));
  }
  if (!(column_d < y_limit))
    bad("a column of fpga.col_target = " + std::to_string(f.col_target) +
        " particles would be about " + format_double(column_d) +
        " diameters wide in this domain "
        "(scenario.height = " +
        format_double(s.height) + " diameters" +
        (s.kind == ScenarioKind::implosion ? std::string()
                                           : ", scenario.packing = " + format_double(s.packing)) +
        "), but x is stored relative to the column's left boundary in the signed position "
        "word; allowed: less than 2^(fpga.word_bits-1-fpga.pos_frac_bits) = " +
        format_double(y_limit) + " diameters (raise scenario.height, or lower fpga.col_target)");
}

// The stable fraction of the time step, then the resolved stiffness and time step. Each key is
// in range on its own, but their products can still reach 0 or infinity (physics.kn = max with
// scenario.speed = 0 gives kn = 0 and dt = inf; an extreme radius or mass gives dt = 0): refuse
// them here, before anything runs, rather than in the float reference after the platform has
// already run and written.
void CrossKeyChecks::time_step() {
  if (!(c.physics.dt_fraction <= 0.5))
    bad("physics.dt_fraction = " + format_double(c.physics.dt_fraction) +
        " is unstable; allowed: physics.dt_fraction <= 0.5");
  kn_limit = max_stiffness(c);  // with q = fpga.min_step_lsb
  kn = ph.kn_is_max ? kn_limit : ph.kn;
  const std::string kn_text =
      ph.kn_is_max ? "physics.kn = max (= " + format_double(kn) +
                         " N/m, derived from scenario.speed = " + format_double(c.scenario.speed) +
                         ", physics.mass, physics.radius, "
                         "physics.dt_fraction, fpga.pos_frac_bits, fpga.min_step_lsb)"
                   : "physics.kn = " + format_double(kn);
  if (!(kn > 0) || !std::isfinite(kn))
    bad(kn_text + " is not a positive finite stiffness" +
        (ph.kn_is_max ? std::string("; with scenario.speed = 0 there is no derived limit: set "
                                    "physics.kn to a number in (0, 1e+15]")
                      : std::string()));
  dt = ph.dt_fraction * std::sqrt(ph.mass / kn);
  if (!(dt > 0) || !std::isfinite(dt))
    bad("the time step physics.dt_fraction * sqrt(physics.mass / physics.kn) = " +
        format_double(ph.dt_fraction) + " * sqrt(" + format_double(ph.mass) + " / " +
        format_double(kn) + ") = " + format_double(dt) +
        " s is not a positive finite number; allowed: physics.mass / physics.kn in [1e-300, "
        "1e+300]");
  if (!(0.5 * ph.mass * ph.radius * ph.radius > 0))
    bad("the moment of inertia physics.mass * physics.radius^2 / 2 = " + format_double(ph.mass) +
        " * " + format_double(ph.radius) + "^2 / 2 underflows to 0");
}

// Formats and constants that cannot hold the scenario's values: each key is in range on its
// own, but together they give a run whose physics means nothing although it completes. The
// value's origin (file:line, --set, checkpoint) is named for every key involved.
// The float reference (software/reference/reference.cpp) holds its constants in 32-bit float:
// one outside float's normal range becomes 0 or infinity there, and the reference's positions
// NaN or frozen (a mass of 1e-100 gives kn = 1.6e-98 N/m, 0 in float: no contact force).
void CrossKeyChecks::float_reference_constants() const {
  const double gravity = this->gravity();
  const double inertia = 0.5 * ph.mass * ph.radius * ph.radius;
  const struct { const char* what; double v; } consts[] = {
      {"the normal stiffness physics.kn", kn},
      {"the shear stiffness physics.kt_ratio * physics.kn", ph.kt_ratio * kn},
      {"the normal force at one radius of overlap physics.kn * physics.radius", kn * ph.radius},
      {"the time step", dt},
      {"dt / physics.mass", dt / ph.mass},
      {"dt / (physics.mass * physics.radius^2 / 2)", dt / inertia},
      {"the weight physics.mass * physics.gravity", ph.mass * gravity},
      {"physics.gamma_n", ph.gamma_n},
      {"physics.gamma_t_ratio * physics.gamma_n", ph.gamma_t_ratio * ph.gamma_n},
      {"physics.kt_ratio * physics.kn * dt", ph.kt_ratio * kn * dt},
  };
  for (const auto& k : consts) {
    const double a = std::fabs(k.v);
    if (a != 0 && !(a >= std::numeric_limits<float>::min() && a <= std::numeric_limits<float>::max()))
      bad(std::string(k.what) + " = " + format_double(k.v) +
          " is outside the 32-bit float range of the "
          "software reference (" +
          format_double(std::numeric_limits<float>::min()) + " .. " +
          format_double(std::numeric_limits<float>::max()) +
          "), which would hold it as 0 or infinity; "
          "from " +
          from_list({"physics.mass", "physics.radius", "physics.kn", "scenario.speed",
                     "physics.dt_fraction"}));
  }
}

// The datapath's position and velocity formats against the radius, the initial speed and
// gravity's increment per step.
void CrossKeyChecks::formats_hold_scenario() const {
  const double d = 2 * ph.radius;
  // Position format: the radius is half a diameter, 2^(pos_frac_bits-1) position LSB.
  if (f.pos_frac_bits < 1)
    bad(from("fpga.pos_frac_bits") + " = 0: the disc radius, 2^(fpga.pos_frac_bits-1) = 0.5 "
        "position LSB, rounds to 0; allowed: fpga.pos_frac_bits >= 1");
  // Velocity format: the initial speed in diameters per step, speed dt / d, must be at least one
  // velocity LSB (2^-fpga.vel_frac_bits) or every initial velocity is loaded as 0, and below the
  // format's largest value 2^(word_bits-1-vel_frac_bits) or every one saturates.
  if (c.scenario.kind != ScenarioKind::deposit && c.scenario.speed > 0) {
    const double v_step = c.scenario.speed * dt / d;
    const double lsb = std::ldexp(1.0, -f.vel_frac_bits);
    const double vmax = std::ldexp(1.0, f.word_bits - 1 - f.vel_frac_bits);
    if (v_step < lsb)
      bad("the initial speed, scenario.speed * dt / (2 physics.radius) = " + format_double(v_step) +
          " diameters per step, is below one velocity LSB 2^-fpga.vel_frac_bits = " +
          format_double(lsb) +
          ": every initial velocity would be loaded as 0; allowed: fpga.vel_frac_bits >= " +
          std::to_string(static_cast<int>(std::ceil(-std::log2(v_step)))) + "; from " +
          from_list({"fpga.vel_frac_bits", "scenario.speed", "physics.kn", "physics.dt_fraction"}));
    if (!(v_step < vmax))
      bad("the initial speed, scenario.speed * dt / (2 physics.radius) = " + format_double(v_step) +
          " diameters per step, does not fit the velocity format (largest value "
          "2^(fpga.word_bits-1-fpga.vel_frac_bits) = " +
          format_double(vmax) + "): every initial velocity would saturate; from " +
          from_list({"fpga.vel_frac_bits", "fpga.word_bits", "scenario.speed", "physics.kn"}));
  }
  const double gravity = this->gravity();
  const double g_step = gravity * dt * dt / d;  // velocity increment per step, d/step
  if (gravity > 0 && g_step * std::ldexp(1.0, f.vel_frac_bits) < 0.5)
    bad("gravity's velocity increment per step, physics.gravity * dt^2 / (2 physics.radius) = " +
        format_double(g_step) + " diameters per step, rounds to 0 in the velocity format (LSB 2^-" +
        std::to_string(f.vel_frac_bits) + "): the discs would not fall; from " +
        from_list({"physics.gravity", "fpga.vel_frac_bits", "physics.kn", "physics.mass"}));
}

// Dashpots (docs/physics.md): per step the normal dashpot changes two discs' relative normal
// velocity by 2 gamma_n dt / m of itself, the tangential one the relative tangential velocity
// (translation and spin, I = m R^2 / 2) by 6 gamma_t dt / m. Past 1 the explicit update
// reverses the relative motion instead of stopping it, and past 2 it grows: damping then adds
// energy (configs/small.ini with physics.gamma_n = 110 ends with 17 % more than it started
// with, and no saturation). Allowed: at most stopping it within one step.
void CrossKeyChecks::dashpots() const {
  const double cn = 2 * ph.gamma_n * dt / ph.mass;
  const double ct = 6 * ph.gamma_t_ratio * ph.gamma_n * dt / ph.mass;
  if (cn > 1)
    bad("the normal dashpot's share per step, 2 physics.gamma_n dt / physics.mass = 2 * " +
        format_double(ph.gamma_n) + " * " + format_double(dt) + " / " + format_double(ph.mass) +
        " = " + format_double(cn) +
        ", is above 1: the explicit update would reverse two discs' relative velocity and "
        "damping would add energy; allowed: physics.gamma_n <= " +
        format_double(ph.mass / (2 * dt)) + " N s/m here; from " +
        from_list({"physics.gamma_n", "physics.mass", "physics.kn", "physics.dt_fraction"}));
  if (ct > 1)
    bad("the tangential dashpot's share per step, 6 physics.gamma_t_ratio physics.gamma_n dt / "
        "physics.mass = " +
        format_double(ct) +
        ", is above 1: the explicit update would reverse the "
        "relative tangential velocity and damping would add energy; allowed: "
        "physics.gamma_t_ratio * physics.gamma_n <= " +
        format_double(ph.mass / (6 * dt)) + " N s/m here; from " +
        from_list({"physics.gamma_n", "physics.gamma_t_ratio", "physics.mass", "physics.kn"}));
}

// Stiffness past what the datapath can integrate: a disc at scenario.speed must advance by at
// least one position LSB per step (q = 1, the hard limit of docs/fixed-point.md), or the
// movement update's rounding leaves it standing still. Only where the speed is the initial
// motion (implosion, random); deposit starts at rest.
void CrossKeyChecks::stiffness_within_datapath() const {
  if (ph.kn_is_max || c.scenario.kind == ScenarioKind::deposit || !(c.scenario.speed > 0)) return;
  const double hard = kn_limit * f.min_step_lsb * f.min_step_lsb;  // q = 1
  if (kn > hard)
    bad("physics.kn = " + format_double(kn) + " N/m is stiffer than the " +
        std::to_string(f.word_bits) +
        "-bit datapath can integrate at scenario.speed = " + format_double(c.scenario.speed) +
        " m/s: a disc would move less than one position LSB per step and stand still; "
        "allowed: physics.kn <= physics.mass * (scenario.speed * physics.dt_fraction * "
        "2^fpga.pos_frac_bits / (2 * physics.radius))^2 = " +
        format_double(hard) + " N/m (physics.kn = max gives " + format_double(kn_limit) + " N/m, " +
        std::to_string(f.min_step_lsb) + " LSB per step)");
}

}  // namespace

void validate(const Config& c) {
  CrossKeyChecks check(c);
  check.column_thresholds_and_words();
  check.domain_fits_words_and_sram();
  check.particles_fit_domain();
  check.column_fits_position_word();
  check.time_step();
  check.float_reference_constants();
  check.formats_hold_scenario();
  check.dashpots();
  check.stiffness_within_datapath();
}

namespace {

// A name for a comment line: a control character in it (a file name with a newline) would end
// the comment and make the text unreadable, so it is shown as '?'.
std::string comment_safe(std::string s) {
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return s;
}

std::string print(const Config& cfg, bool origins) {
  std::string out = "# demvp configuration, fully resolved (from " + comment_safe(cfg.source) + ")\n";
  if (origins)
    out += "# after each value, where it was set: FILE:LINE (the file or one of its bases), the --set "
           "argument, or default\n";
  const char* section = nullptr;
  for (const Key& k : keys()) {
    if (!section || std::strcmp(section, k.section) != 0) {
      out += std::string(section ? "\n" : "") + "[" + k.section + "]\n";
      section = k.section;
    }
    std::string line = std::string(k.name) + " = " + format_value(k, cfg);
    if (origins) {
      constexpr size_t kColumn = 36;  // the origins in one column where the values allow
      line.resize(std::max(line.size() + 2, kColumn), ' ');
      const auto it = cfg.origin.find(k.full());
      line += "# " + (it == cfg.origin.end() ? std::string("default") : comment_safe(it->second));
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

std::string print_config(const Config& cfg) { return print(cfg, false); }

std::string print_config_with_origins(const Config& cfg) { return print(cfg, true); }

std::string config_reference_markdown() {
  const Config defaults;
  std::string out;
  const char* section = nullptr;
  auto cell = [](std::string s) {
    std::string r;
    for (char ch : s) r += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return r;
  };
  for (const Key& k : keys()) {
    if (!section || std::strcmp(section, k.section) != 0) {
      section = k.section;
      out += std::string(out.empty() ? "" : "\n") + "## [" + section + "]\n\n";
      out += "| key | default | unit | allowed | description |\n";
      out += "| --- | --- | --- | --- | --- |\n";
    }
    out += "| `" + k.full() + "` | `" + format_value(k, defaults) + "` | " + cell(k.unit) +
           " | " + cell(allowed(k)) + " | " + cell(k.description) + " |\n";
  }
  return out;
}

}  // namespace demvp

namespace demvp {

int sram_record_bytes(const Config& c) { return record_layout_table(c).bytes; }

std::string configuration_doc() {
  const Config d;
  const double y = std::ldexp(1.0, d.fpga.word_bits - 1 - d.fpga.pos_frac_bits);
  const std::string half_height = format_double(y), max_height = format_double(2 * y);
  return R"(# Configuration reference

<!-- Generated by software/tools/gen_config_doc.cpp from the parameter declarations of
     software/config/params/*.hpp (the key table of software/config/config.cpp). Do not edit: run
     `build/<dir>/software/gen_config_doc > docs/configuration.md` instead. -->

A run is described by an initialisation file (paper section 4.2) in an INI-like format:
`[section]` lines, `key = value` lines, comments starting with `#` or `;` (a whole line or the
rest of a line), and blank lines. Every key is optional; a key left out keeps the default below.
A key may be set only once per file; a file may start from a base file (`base = FILE`, "Base
files" below). The command line's repeatable `--set section.key=value`
uses the same table and wins over the file. `--print-config` prints every key, resolved, in
this same format, each value followed by a comment saying where it was set (`# FILE:LINE` of the
file or base that set it, `# --set '...'`, or `# default`); reading that text back gives the
identical configuration (doubles are printed with the shortest text that round-trips exactly).

Value types:

- *integer*: plain decimal digits with an optional sign; `12.5`, `1e3` and `0x10` are rejected.
- *number*: a finite decimal number, exponent allowed (`30e6`, `2.5e-6`); `nan` and `inf` are
  rejected.
- *words*: enumerations are written as words, exactly as listed (lower case).
- `physics.kn = max`, `physics.gravity = auto` and `host.software_scale = fit` select the
  derived value instead of a number.

Every error names the file and line (or the `--set` argument), the key, and what is allowed,
e.g. `configs/x.ini:12: key 'fpga.ccus' = 0 is out of range; allowed: integer 1..64`.
An unknown key is answered with the closest key name when one is near.

After parsing, cross-key checks (validate) reject, before anything is allocated:

- `fpga.col_low < fpga.col_high <= fpga.bram_capacity`, and
  `fpga.col_low <= fpga.col_target <= fpga.col_high`;
- `fpga.pos_frac_bits < fpga.word_bits`, `fpga.vel_frac_bits <= fpga.word_bits + 8`,
  `sram.word_bits` a multiple of 8;
- a domain too tall for the signed position word: y is stored relative to the domain's
  mid-height, so `scenario.height / 2 < 2^(fpga.word_bits - 1 - fpga.pos_frac_bits)` diameters
  ()" + half_height + R"( with the defaults, so `scenario.height < )" + max_height + R"(`);
- `fpga.slot_policy = sector` with other than six slots; `fpga.record_layout = paper` with
  another slot policy or more than 2^24 particles (its 24-bit id);
- more particles than the boards' SRAM column areas hold at `fpga.col_target` particles a
  column (Eq. 9; the boards check their actual columns when they are built);
- particles that cannot fit the domain: `scenario.packing < 0.8` for random and deposit, at
  least one lattice row (`scenario.height >= scenario.spacing`) for implosion;
- `physics.dt_fraction <= 0.5` (stability of the central-difference integration);
- formats and constants that cannot hold the scenario's values: every constant the 32-bit
  float reference holds (kn, kt, kn R, dt, dt / m, dt / I, the weight, the dashpots, kt dt) in
  float's normal range; the initial speed `scenario.speed * dt / d` at least one velocity LSB
  (`2^-fpga.vel_frac_bits`) and below the velocity format's largest value; gravity's increment
  per step not rounding to 0; `fpga.pos_frac_bits >= 1` (the radius is half a diameter);
  `2 physics.gamma_n dt / physics.mass <= 1` and
  `6 physics.gamma_t_ratio physics.gamma_n dt / physics.mass <= 1` (a dashpot may stop two
  discs' relative motion within one step, not reverse it: past that damping adds energy).

Each cross-key error names where every key it mentions was set (file:line, `--set`, or the
checkpoint's text on `--restart`).

The scenarios (software/scenario/scenario.cpp), with d = 2 `physics.radius` and domain height
H = `scenario.height` d:

- *implosion*: square lattice of spacing s = `scenario.spacing` d, rows = floor(H / s) with the
  first row at y = s/2, filled column by column (ids in that order), columns = ceil(N / rows),
  width = columns s; every disc moves at `scenario.speed` towards the domain centre.
- *random*: non-overlapping discs at area fraction `scenario.packing` in a W x H box,
  W = N pi R^2 / (packing H). Up to a packing of 0.45 by random sequential addition on a cell
  grid; denser (or if addition stalls) from a triangular lattice at the target density
  randomised by hard-disc Monte Carlo moves. Velocities in random directions of magnitude
  `scenario.speed`.
- *deposit*: placed like random, at rest; gravity from `physics.gravity` (auto = 9.81).

Before a run the host warns when a column of `fpga.col_min_width` diameters is expected to hold
more than `fpga.bram_capacity` particles (overflow likely: the domain is too tall), and when it
would hold more than `fpga.col_high`.

## Base files

A file may start from another: a `base = FILE` line before the first `[section]` reads FILE
first, and the file's own keys then override it. FILE is relative to the directory of the file
that names it (or absolute; it cannot hold `#` or `;`, which start a comment); a file has at
most one base, and a base may have its own, up to eight files in one chain. A configuration is resolved in this order, a later value winning:

1. the defaults below;
2. the base (itself resolved the same way, its base first);
3. the file's own keys, in order (a key twice in one file is refused; a key of the base is not
   a duplicate: the file overrides it);
4. the `--set` overrides, in command-line order.

A base that cannot be read, a cycle (a file that is, through its bases, its own base) and a
chain of more than eight files are refused, naming the file and line of the `base` line. An error
inside a base names the base's file and line, and the line that named the base. Each value's
origin is the file and line that set it last, which `--print-config` shows and cross-key errors
name. `configs/whatif-*.ini` are `base = benchmark.ini` (or another what-if) with the keys they
change:

```
build/release/platform/dem_platform --config configs/whatif-clocks300-ddr.ini --set fpga.ccus=2 --print-config | grep -v default
```

)" + config_reference_markdown();
}

}  // namespace demvp
