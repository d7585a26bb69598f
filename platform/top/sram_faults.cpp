#include "top/sram_faults.hpp"

#include <cinttypes>
#include <cstdio>
#include <sstream>

#include "engine/sram_record.hpp"
#include "io/numbers.hpp"

namespace demvp {

namespace {

// A non-negative decimal integer in [lo, hi] (the executables' one number parser,
// software/io/numbers.hpp), or a ConfigError naming the option and the key.
uint64_t number(const std::string& option, const std::string& key, const std::string& v, uint64_t lo,
                uint64_t hi) {
  return io::parse_unsigned(option + " " + key + "=", v, lo, hi);
}

}  // namespace

FaultInjector::Fault parse_fault(const std::string& text, const Config& cfg, int64_t start_step) {
  const std::string opt = "--inject-fault '" + echo_value(text) + "':";
  FaultInjector::Fault f;
  bool have_bank = false, have_offset = false, have_bit = false, have_step = false, have_bram = false;
  const io::SpecKeys spec(opt, text);  // each key once
  for (const std::string& key : spec.keys()) {
    const std::string& v = spec.value(key);
    if (key == "board") {
      f.board = static_cast<int>(number(opt, key, v, 0, static_cast<uint64_t>(cfg.platform.boards - 1)));
    } else if (key == "exchange") {
      const size_t dot = v.find('.');
      const std::string side = dot == std::string::npos ? "" : v.substr(dot + 1);
      if (side != "left" && side != "right")
        throw ConfigError(opt + " exchange=" + echo_value(v) + ": allowed: BOARD.left or BOARD.right");
      f.board = static_cast<int>(number(opt, key, v.substr(0, dot), 0, static_cast<uint64_t>(cfg.platform.boards - 1)));
      f.side = side == "left" ? 0 : 1;
    } else if (key == "bram") {
      f.bram = static_cast<int>(number(opt, key, v, 0, sc::Board::kBramSlots - 1));
      have_bram = true;
    } else if (key == "bank") {
      f.bank = static_cast<int>(number(opt, key, v, 0, static_cast<uint64_t>(cfg.sram.banks - 1)));
      have_bank = true;
    } else if (key == "offset") {
      f.offset = number(opt, key, v, 0, static_cast<uint64_t>(cfg.sram.bank_bytes - 1));
      have_offset = true;
    } else if (key == "bit") {
      f.bit = static_cast<int>(number(opt, key, v, 0, 7));
      have_bit = true;
    } else if (key == "step") {
      have_step = true;
      f.field = v;
    } else {
      throw ConfigError(opt + " unknown key '" + echo_value(key) + "'; allowed: bank, bram, offset, bit, step, board, exchange");
    }
  }
  if (spec.has("board") && spec.has("exchange"))
    throw ConfigError(opt + " exchange=N.side names the board; allowed: board= or exchange=, not both");
  if (have_step) {
    const std::string v = f.field;
    f.field.clear();
    // A fault fires only in the steps this run simulates: after a restart's step.
    const std::string from = start_step > 0 ? " (the run restarts after step " + std::to_string(start_step) + ")" : "";
    if (have_bram) {  // during a step: the load of that step
      if (start_step + 1 > cfg.run.steps)
        throw ConfigError(opt + " the run simulates no step" + from);
      f.step = static_cast<int64_t>(number(opt + from, "step", v, static_cast<uint64_t>(start_step + 1),
                                           static_cast<uint64_t>(cfg.run.steps)));
    } else {
      if (cfg.run.steps < start_step + 2)
        throw ConfigError(opt + " a fault lands at a boundary between steps; run.steps = " +
                          std::to_string(cfg.run.steps) + " has none" + from + " (allowed: run.steps >= " +
                          std::to_string(start_step + 2) + ")");
      f.step = static_cast<int64_t>(number(opt + from, "step", v, static_cast<uint64_t>(start_step + 1),
                                           static_cast<uint64_t>(cfg.run.steps - 1)));
    }
  }
  if (have_bram && (have_bank || f.side >= 0))
    throw ConfigError(opt + " bram= names a block RAM slot, bank= a stored byte, exchange= an edge column: one of them");
  if (have_bram) have_bank = true;
  if (f.side >= 0 && have_bank)
    throw ConfigError(opt + " exchange= names an edge column in flight, bank= a stored byte: one or the other");
  if ((!have_bank && f.side < 0) || !have_offset || !have_bit || !have_step)
    throw ConfigError(opt + " needs bank=B,offset=O,bit=K,step=S (board=N optional), "
                      "bram=S,offset=O,bit=K,step=N (board=N optional), or exchange=N.left|N.right,offset=O,bit=K,step=S");
  return f;
}

SramDump parse_dump(const std::string& text, const Config& cfg) {
  const std::string opt = "--dump-sram '" + echo_value(text) + "':";
  SramDump d;
  std::string rest = text;
  const size_t dot = rest.find('.');
  const size_t colon = rest.find(':');
  if (dot != std::string::npos && (colon == std::string::npos || dot < colon)) {
    d.board = static_cast<int>(number(opt, "board", rest.substr(0, dot), 0,
                                      static_cast<uint64_t>(cfg.platform.boards - 1)));
    rest = rest.substr(dot + 1);
  }
  std::vector<std::string> parts;
  std::stringstream in(rest);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (parts.size() != 3) throw ConfigError(opt + " allowed: [BOARD.]BANK:OFFSET:LEN");
  d.bank = static_cast<int>(number(opt, "bank", parts[0], 0, static_cast<uint64_t>(cfg.sram.banks - 1)));
  d.offset = number(opt, "offset", parts[1], 0, static_cast<uint64_t>(cfg.sram.bank_bytes - 1));
  d.bytes = number(opt, "length", parts[2], 1,
                   std::min<uint64_t>(65536, static_cast<uint64_t>(cfg.sram.bank_bytes) - d.offset));
  return d;
}

ColumnDump parse_column_dump(const std::string& text, const Config& cfg) {
  const std::string opt = "--dump-column '" + echo_value(text) + "':";
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw ConfigError(opt + " allowed: BOARD:COLUMN");
  ColumnDump d;
  d.board = static_cast<int>(number(opt, "board", text.substr(0, colon), 0,
                                    static_cast<uint64_t>(cfg.platform.boards - 1)));
  d.column = static_cast<int>(number(opt, "column", text.substr(colon + 1), 0, 1u << 20));
  return d;
}

void check_column_dump(PlatformTop& top, const ColumnDump& d) {
  const std::string opt = "--dump-column '" + std::to_string(d.board) + ":" + std::to_string(d.column) + "': ";
  if (d.column >= top.engine().columns())
    throw ConfigError(opt + "allowed: a column 0 .. " + std::to_string(top.engine().columns() - 1));
  const int owner = top.engine().owner(d.column);
  if (owner != d.board)
    throw ConfigError(opt + "board " + std::to_string(d.board) + " does not compute column " +
                      std::to_string(d.column) + "; allowed: board " + std::to_string(owner));
}

std::string dump_column(PlatformTop& top, const ColumnDump& d) {
  check_column_dump(top, d);
  sc::Board& b = top.board(d.board);
  const auto [bank, offset] = b.column_location(d.column);
  const size_t rb = b.record().bytes();
  const int64_t n = top.engine().population(d.column);
  std::ostringstream o;
  o << "SRAM board " << d.board << " column " << d.column << ": " << n << " records at bank " << bank << " bytes "
    << offset << " .. " << offset + n * rb - (n > 0 ? 1 : 0) << " (" << hw::to_string(b.record().layout())
    << " record, " << rb << " bytes; --dump-sram " << d.board << "." << bank << ":" << offset << ":" << rb
    << " shows the first in hex)\n";
  std::vector<uint8_t> rec(rb);
  for (int64_t r = 0; r < n; ++r) {
    const uint64_t start = offset + static_cast<uint64_t>(r) * rb;
    b.bank(bank).dbg_read(start, rec.data(), rb);
    o << "  column " << d.column << " record " << r << " @" << start << ": " << b.record().decode(rec.data()) << "\n";
  }
  return o.str();
}

std::string dump_sram(PlatformTop& top, const SramDump& d) {
  sc::Board& b = top.board(d.board);
  std::vector<uint8_t> bytes(d.bytes);
  b.bank(d.bank).dbg_read(d.offset, bytes.data(), bytes.size());
  std::ostringstream o;
  char line[32];
  o << "SRAM board " << d.board << " bank " << d.bank << " bytes " << d.offset << " .. "
    << d.offset + d.bytes - 1 << " (" << hw::to_string(b.record().layout()) << " record, "
    << b.record().bytes() << " bytes):\n";
  for (size_t i = 0; i < bytes.size(); i += 16) {
    std::snprintf(line, sizeof line, "  %08" PRIx64 " ", d.offset + i);
    o << line;
    for (size_t j = i; j < std::min(bytes.size(), i + 16); ++j) {
      std::snprintf(line, sizeof line, " %02x", bytes[j]);
      o << line;
    }
    o << "\n";
  }
  const size_t rb = b.record().bytes();
  for (uint64_t at = d.offset; at < d.offset + d.bytes;) {
    uint64_t in_area = 0;
    const int k = b.column_at(d.bank, at, in_area);
    if (k < 0) {
      ++at;
      continue;
    }
    const uint64_t first = (in_area + rb - 1) / rb;  // the first record starting in the range
    const uint64_t area = at - in_area;
    for (uint64_t r = first; r < static_cast<uint64_t>(top.engine().population(k)); ++r) {
      const uint64_t start = area + r * rb;
      if (start + rb > d.offset + d.bytes) break;
      std::vector<uint8_t> rec(rb);
      b.bank(d.bank).dbg_read(start, rec.data(), rb);
      o << "  column " << k << " record " << r << " @" << start << ": " << b.record().decode(rec.data()) << "\n";
    }
    at = area + b.column_bytes();
  }
  return o.str();
}

std::string describe_fault(PlatformTop& top, const FaultInjector::Fault& f) {
  std::ostringstream o;
  if (f.bram >= 0) {
    o << "board " << f.board << " block RAM " << f.bram << " byte " << f.offset << " bit " << f.bit << " in step "
      << f.step << ": ";
    if (!f.done) return o.str() + "not injected (no column was loaded into that slot in that step)";
    if (f.record < 0) return o.str() + "column " + std::to_string(f.column) + ", past its records (no effect)";
    return o.str() + "column " + std::to_string(f.column) + " record " + std::to_string(f.record) + " (particle " +
           std::to_string(f.id) + "), field " + f.field;
  }
  if (f.side >= 0)
    o << "edge column board " << f.board << " sends " << (f.side == 0 ? "left" : "right") << " in step " << f.step
      << ", byte " << f.offset << " bit " << f.bit << " flipped in flight: ";
  else
    o << "board " << f.board << " bank " << f.bank << " byte " << f.offset << " bit " << f.bit << " after step "
      << f.step << ": ";
  if (!f.done) return o.str() + "not injected (the run ended before)";
  if (f.column < 0) return o.str() + "outside every column area (no effect)";
  if (f.record < 0) return o.str() + "column " + std::to_string(f.column) + ", past its records (no effect)";
  o << "column " << f.column << " record " << f.record << " (particle " << f.id << ")";
  int bit = 0;
  const hw::SramRecord::Field* fd = fault_field(top, f, bit);
  if (fd) return o.str() + ", field " + fd->name + " bit " + std::to_string(bit);
  return o.str() + ", padding (no effect)";
}

const hw::SramRecord::Field* fault_field(PlatformTop& top, const FaultInjector::Fault& f, int& bit) {
  if (f.bram >= 0 || !f.done || f.record < 0) return nullptr;
  sc::Board& b = top.board(f.board);
  uint64_t in_area = f.offset;
  if (f.side < 0) b.column_at(f.bank, f.offset, in_area);
  // The record layout's field table: the field whose bits hold this one.
  const int at = static_cast<int>(in_area % b.record().bytes()) * 8 + f.bit;
  for (const auto& fd : b.record().fields()) {
    const int first = fd.byte_offset * 8 + fd.bit;
    if (at >= first && at < first + fd.bits) {
      bit = at - first;
      return &fd;
    }
  }
  return nullptr;
}

Json fault_json(PlatformTop& top, const FaultInjector::Fault& f) {
  Json j = Json::object();
  j["kind"] = f.bram >= 0 ? "bram" : f.side >= 0 ? "exchange" : "sram";
  j["board"] = f.board;
  if (f.bram >= 0) j["bram_slot"] = f.bram;
  else if (f.side >= 0) j["lane"] = f.side == 0 ? "left" : "right";
  else j["bank"] = f.bank;
  j["offset"] = static_cast<int64_t>(f.offset);
  j["bit"] = f.bit;
  j["step"] = f.step;
  j["when"] = f.bram >= 0 ? "when a column is loaded into the slot in step " + std::to_string(f.step)
              : f.side >= 0 ? "in flight in step " + std::to_string(f.step)
                            : "at the boundary after step " + std::to_string(f.step);
  j["injected"] = f.done;
  j["column"] = f.done && f.column >= 0 ? Json(f.column) : Json();
  j["record"] = f.done && f.record >= 0 ? Json(f.record) : Json();
  j["particle"] = f.done && f.record >= 0 ? Json(static_cast<int64_t>(f.id)) : Json();
  int bit = 0;
  const hw::SramRecord::Field* fd = fault_field(top, f, bit);
  if (f.bram >= 0) {
    j["field"] = f.done && f.record >= 0 ? Json(f.field) : Json();
    j["field_bit"] = Json();
  } else {
    j["field"] = fd ? Json(fd->name) : Json();
    j["field_bit"] = fd ? Json(bit) : Json();
  }
  const int read = top.fault_injector().read(f);
  j["read_before_overwritten"] = read < 0 ? Json() : Json(read == 1);
  j["effect"] = describe_fault(top, f);
  return j;
}

}  // namespace demvp
