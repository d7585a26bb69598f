// Reads the netlist Yosys wrote for one unit (write_json after synth_xilinx -family xcve) and
// prints what it holds: 4-input LUTs (LUT1..LUT4, and INV, each a LUT on a Virtex-E), flip-flops,
// carry cells (MUXCY, XORCY, MULT_AND), the F5/F6 multiplexers, block RAMs, and the longest
// combinational path in LUT levels (with the carry cells on it) into each pipeline stage's
// registers. A register belongs to stage N when its name ends in _sN (rtl/*.v), to stage
// DIV_FIRST + k when it is the k-th register of a divider (fu_divider's NAME_r[k]), and to the
// last stage when it drives an output port. With --calibrated UNIT (ccu, fu, mu) it fails unless
// the LUT count is the one sc_models/resources/resources.hpp's Synthesised holds for the unit.
//   synth_report --json FILE --top NAME --last N [--div-first N] [--tsv FILE] [--calibrated UNIT]
#include <algorithm>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "resources/resources.hpp"

using json = nlohmann::json;

namespace {

struct Arrival {
  int luts = 0, carry = 0;
  bool operator<(const Arrival& o) const { return luts != o.luts ? luts < o.luts : carry < o.carry; }
};

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool is_ff(const std::string& t) { return starts(t, "FD"); }
bool is_ram(const std::string& t) { return starts(t, "RAMB"); }
bool is_lut(const std::string& t) { return starts(t, "LUT") || t == "INV"; }
bool is_carry(const std::string& t) { return t == "MUXCY" || t == "XORCY" || t == "MULT_AND"; }

// s[from, to) is a decimal number of 1 to 6 digits.
bool digits(const std::string& s, size_t from, size_t to) {
  if (from >= to || to - from > 6) return false;
  for (size_t i = from; i < to; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

// N of a name ending in _sN or _sN[i] (a stage's register), else -1.
int stage_suffix(const std::string& s) {
  size_t end = s.size();
  if (end > 0 && s[end - 1] == ']') {  // a bit: [i]
    const size_t open = s.rfind('[');
    if (open == std::string::npos || !digits(s, open + 1, end - 1)) return -1;
    end = open;
  }
  size_t b = end;
  while (b > 0 && s[b - 1] >= '0' && s[b - 1] <= '9') --b;
  if (!digits(s, b, end) || b < 2 || s[b - 2] != '_' || s[b - 1] != 's') return -1;
  return std::stoi(s.substr(b, end - b));
}

// k of the first _r[k] in a name (a divider's k-th register), else -1.
int divider_index(const std::string& s) {
  for (size_t p = s.find("_r["); p != std::string::npos; p = s.find("_r[", p + 1)) {
    const size_t close = s.find(']', p + 3);
    if (close != std::string::npos && digits(s, p + 3, close)) return std::stoi(s.substr(p + 3, close - p - 3));
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, top, tsv, calibrated;
  int last = 0, div_first = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--json") file = v;
    else if (a == "--top") top = v;
    else if (a == "--last") last = std::stoi(v);
    else if (a == "--div-first") div_first = std::stoi(v);
    else if (a == "--tsv") tsv = v;
    else if (a == "--calibrated") calibrated = v;
    else {
      std::cerr << "synth_report: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  if (file.empty() || top.empty() || last <= 0) {
    std::cerr << "usage: synth_report --json FILE --top NAME --last N [--div-first N] [--tsv FILE]\n";
    return 2;
  }
  std::ifstream in(file);
  if (!in) {
    std::cerr << "synth_report: cannot read '" << file << "'\n";
    return 1;
  }
  const json j = json::parse(in);
  if (!j.contains("modules") || !j["modules"].contains(top)) {
    std::cerr << "synth_report: no module '" << top << "' in " << file << "\n";
    return 1;
  }
  const json& mod = j["modules"][top];

  // Bit -> public net names (the register's among them, for a flip-flop's output: Yosys gives a
  // bit every name it has, such as a wire that copies the register).
  std::map<long, std::vector<std::string>> name_of;
  for (auto& [name, n] : mod["netnames"].items()) {
    if (n.value("hide_name", 0) != 0) continue;
    const auto& bits = n["bits"];
    for (size_t b = 0; b < bits.size(); ++b)
      if (bits[b].is_number()) {
        const long bit = bits[b].get<long>();
        name_of[bit].push_back(name);
      }
  }
  std::set<long> out_bits;
  for (auto& [name, p] : mod["ports"].items())
    if (p["direction"] == "output")
      for (auto& b : p["bits"]) if (b.is_number()) out_bits.insert(b.get<long>());

  struct Cell { std::string type; std::vector<long> ins, outs; };
  std::vector<Cell> cells;
  std::map<std::string, int> count;
  for (auto& [name, c] : mod["cells"].items()) {
    Cell cell;
    cell.type = c["type"];
    ++count[cell.type];
    for (auto& [port, bits] : c["connections"].items()) {
      const bool out = c["port_directions"][port] == "output";
      for (auto& b : bits)
        if (b.is_number()) (out ? cell.outs : cell.ins).push_back(b.get<long>());
    }
    cells.push_back(cell);
  }
  std::map<long, int> driver;  // bit -> combinational cell driving it
  for (size_t i = 0; i < cells.size(); ++i)
    if (!is_ff(cells[i].type) && !is_ram(cells[i].type))
      for (long b : cells[i].outs) driver[b] = static_cast<int>(i);

  std::map<long, Arrival> memo;
  std::set<long> on_stack;
  // Arrival at bit b: 0 at a register, a RAM, an input or a constant.
  std::function<Arrival(long)> arrival = [&](long b) -> Arrival {
    auto it = memo.find(b);
    if (it != memo.end()) return it->second;
    Arrival a;
    auto d = driver.find(b);
    if (d != driver.end() && !on_stack.count(b)) {
      on_stack.insert(b);
      const Cell& c = cells[static_cast<size_t>(d->second)];
      for (long i : c.ins) a = std::max(a, arrival(i));
      if (is_lut(c.type)) ++a.luts;
      else if (is_carry(c.type)) ++a.carry;
      on_stack.erase(b);
    }
    memo[b] = a;
    return a;
  };

  auto stage_of = [&](long q) -> int {
    if (out_bits.count(q)) return last;
    auto n = name_of.find(q);
    if (n == name_of.end()) return -1;
    for (const std::string& s : n->second) {
      if (const int st = stage_suffix(s); st >= 0) return st;
      if (const int k = divider_index(s); div_first >= 0 && k >= 0) return div_first + k;
    }
    return -1;
  };
  std::map<int, Arrival> per_stage;
  std::map<int, std::string> worst_reg;
  Arrival worst;
  for (const Cell& c : cells) {
    if (!is_ff(c.type) && !is_ram(c.type)) continue;
    int st = -1;
    for (long q : c.outs) st = std::max(st, stage_of(q));
    Arrival a;
    for (long i : c.ins) a = std::max(a, arrival(i));
    auto it = per_stage.find(st);
    if (it == per_stage.end() || it->second < a) {
      per_stage[st] = a;
      for (long q : c.outs)
        if (name_of.count(q)) worst_reg[st] = name_of[q].front();
    }
    worst = std::max(worst, a);
  }
  for (long b : out_bits) worst = std::max(worst, arrival(b));

  int luts = 0, ffs = 0, carry = 0, muxf = 0, rams = 0;
  for (auto& [t, n] : count) {
    if (is_lut(t)) luts += n;
    else if (is_ff(t)) ffs += n;
    else if (is_carry(t)) carry += n;
    else if (starts(t, "MUXF")) muxf += n;
    else if (is_ram(t)) rams += n;
  }
  std::cout << top << ": " << luts << " LUT4, " << ffs << " flip-flops, " << carry
            << " carry cells, " << muxf << " F5/F6 muxes, " << rams << " block RAMs; longest path "
            << worst.luts << " LUT levels (+" << worst.carry << " carry cells)\n";
  std::cout << "  per stage (LUT levels +carry cells into its registers):";
  for (auto& [st, a] : per_stage)
    std::cout << " " << (st < 0 ? std::string("?") : "s" + std::to_string(st)) << " " << a.luts << "+" << a.carry;
  std::cout << "\n  cells:";
  for (auto& [t, n] : count) std::cout << " " << t << " " << n;
  std::cout << "\n";
  if (!calibrated.empty()) {
    using S = demvp::resources::Synthesised;
    const int64_t want = calibrated == "ccu" ? S::contact_check_luts
                         : calibrated == "fu" ? S::force_update_luts
                         : calibrated == "mu" ? S::movement_update_luts : -1;
    if (want < 0) {
      std::cerr << "synth_report: --calibrated takes ccu, fu or mu, not '" << calibrated << "'\n";
      return 2;
    }
    if (want != luts) {
      std::cerr << "synth_report: " << top << " synthesises to " << luts
                << " LUTs, but sc_models/resources/resources.hpp's Synthesised holds " << want
                << ": update the calibration (and docs/rtl.md, docs/exploration.md)\n";
      return 1;
    }
  }
  if (!tsv.empty()) {
    std::ofstream f(tsv, std::ios::trunc);
    f << top << "\t" << luts << "\t" << ffs << "\t" << carry << "\t" << muxf << "\t" << rams << "\t"
      << worst.luts << "\t" << worst.carry << "\t";
    bool first = true;
    for (auto& [st, a] : per_stage) {
      f << (first ? "" : " ") << (st < 0 ? std::string("?") : "s" + std::to_string(st)) << ":" << a.luts << "+" << a.carry;
      first = false;
    }
    f << "\n";
    if (!f) {
      std::cerr << "synth_report: cannot write '" << tsv << "'\n";
      return 1;
    }
  }
  return 0;
}
