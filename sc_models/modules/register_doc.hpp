// docs/architecture.md's register table ("How the host reaches a board"), printed from the
// register map (sc_models/modules/board_registers.hpp) by sc_models/tools/gen_register_table.cpp;
// tests/unit/test_register_map.cpp fails when the committed table differs.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "modules/board_registers.hpp"

namespace demvp::sc::regs {

// The lines that enclose the generated table in a document.
inline constexpr const char* kTableBegin =
    "<!-- register table: generated from sc_models/modules/board_registers.hpp by gen_register_table -->";
inline constexpr const char* kTableEnd = "<!-- end of the register table -->";

inline std::string hex(uint64_t v, int digits) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return b;
}

inline std::string access_text(const RegSpec& r) {
  switch (r.access) {
    case Access::r: return "R";
    case Access::w: return "W";
    case Access::rw:
    case Access::rw_act: return r.read_mask == 0 ? "W (reads 0)" : "R/W";
    case Access::w1c: return "R, W1C";
  }
  return "?";
}

// One row per register (an array's element k at its offset + stride k), a row per reserved gap.
inline std::string markdown_table() {
  std::string t = "| offset | name | access | reset | debug write | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
  uint64_t next = 0;  // one past the last single register
  bool arrays = false;
  for (const RegSpec& r : kMap) {
    if (!arrays && r.offset > next)
      t += "| " + hex(next, 3) + " .. " + hex(r.offset - 4, 3) + " | | | | | reserved: TLM_ADDRESS_ERROR_RESPONSE |\n";
    std::string offset = hex(r.offset, 3), name = r.name;
    if (r.is_array()) {
      arrays = true;
      offset += " + " + std::to_string(r.stride) + "k";
      name += "[k]";
    } else {
      next = r.offset + 4;
    }
    const std::string reset = !readable(r.access) ? "-" : r.reset_note ? r.reset_note : hex(r.reset & r.read_mask, 1);
    const char* debug = r.access == Access::rw ? "sets the value" : "refused";
    const std::string meaning = r.block == Block::control_unit ? std::string("control unit: ") + r.meaning : r.meaning;
    t += "| " + offset + " | " + name + " | " + access_text(r) + " | " + reset + " | " + debug + " | " + meaning + " |\n";
  }
  return t;
}

// `doc` with the lines between kTableBegin and kTableEnd replaced by markdown_table().
inline std::string with_table(const std::string& doc) {
  const size_t b = doc.find(std::string(kTableBegin) + "\n");
  const size_t e = doc.find(std::string(kTableEnd) + "\n");
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw std::runtime_error(std::string("no register table: the lines '") + kTableBegin + "' and '" + kTableEnd +
                             "' enclose it");
  const size_t body = b + std::string(kTableBegin).size() + 1;
  return doc.substr(0, body) + markdown_table() + doc.substr(e);
}

}  // namespace demvp::sc::regs
