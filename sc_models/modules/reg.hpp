// Registers as objects, in the manner of vcml's reg<u32> and SCC's sc_register: a Register is
// one row of the board's register map (sc_models/modules/board_registers.hpp) bound to the
// module that serves it, with the module's member that stores its value (if it has one) and its
// callbacks: on_read, a value computed from the module's state; on_write, what a write does. A
// RegisterBank holds the registers of one block of the map and maps TLM payloads onto them.
//
// A timed access (b_transport) is whole aligned 32-bit words of mapped registers, at most
// max_bytes of them (0: any), without byte enables or streaming: else TLM_ADDRESS_ERROR_RESPONSE
// (unaligned, part of a word, too long, a word no register has), TLM_BYTE_ENABLE_ERROR_RESPONSE,
// TLM_BURST_ERROR_RESPONSE, or TLM_COMMAND_ERROR_RESPONSE (a write of a read-only register, a
// read of a write-only one, a command other than read and write). Nothing is done unless every
// word is valid, and an error takes no time; an access takes one `cycle` per word, added to the
// delay before any write's callback runs (which may add its own: a transaction it makes). Words
// are read and written in address order. A read returns on_read's value, else the stored one,
// else 0, under read_mask. A write of v stores v (W1C: clears the stored bits set in v), then
// calls on_write(v, delay).
//
// A debug access (transport_dbg) takes no time and has no side effect. A read returns what a
// timed read would at that moment (read callbacks compute a value and change nothing). A write
// is taken only by the registers whose write only stores (Access::rw): it sets the stored
// value. A debug write that touches any other register (one whose write acts:
// Access::w, rw_act, w1c; or a read-only one) is refused whole: TLM_COMMAND_ERROR_RESPONSE, 0
// bytes, nothing changed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

#include "modules/board_registers.hpp"

namespace demvp::sc {

class RegisterBank;

class Register {
 public:
  using ReadFn = std::function<uint32_t(uint64_t k)>;  // k: the element of an array, else 0
  using WriteFn = std::function<void(uint32_t value, sc_core::sc_time& delay)>;

  // `storage`: the module's member that holds the register's value (none: it stores nothing).
  Register(RegisterBank& bank, const regs::RegSpec& spec, uint32_t* storage = nullptr);
  Register(const Register&) = delete;
  Register& operator=(const Register&) = delete;

  Register& on_read(ReadFn f);
  Register& on_read(std::function<uint32_t()> f);
  Register& on_write(WriteFn f);

  const regs::RegSpec& spec() const { return m_spec; }
  // What a read of element k returns (no side effect).
  uint32_t read(uint64_t k = 0) const;
  // A debug write sets its value (its write only stores).
  bool takes_debug_write() const { return m_spec.access == regs::Access::rw; }

 private:
  friend class RegisterBank;
  void write(uint32_t v, sc_core::sc_time& delay);
  void store(uint32_t v);

  const regs::RegSpec& m_spec;
  uint32_t* m_storage;
  ReadFn m_on_read;
  WriteFn m_on_write;
};

class RegisterBank {
 public:
  // The registers of `block` for a module called `owner`; `cycle`: the time of one word;
  // `columns`: the elements of each array row.
  RegisterBank(std::string owner, regs::Block block, sc_core::sc_time cycle, uint64_t max_bytes, int columns);
  RegisterBank(const RegisterBank&) = delete;
  RegisterBank& operator=(const RegisterBank&) = delete;

  // Called once, when the module has declared its registers and their callbacks: checks the
  // bank against the map (every row of its block one register, each with a value a read returns
  // and an effect of a write; std::logic_error otherwise) and puts the reset values into the
  // storage.
  void complete();

  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    gp.set_response_status(access(gp, &delay));
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
    const tlm::tlm_response_status s = access(gp, nullptr);
    gp.set_response_status(s);
    return s == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
  }
  sc_core::sc_time cycle() const { return m_cycle; }

 private:
  friend class Register;
  void add(Register* r) { m_regs.push_back(r); }
  // The register at `a` and the element there (null: none).
  Register* find(uint64_t a, uint64_t& k) const;
  // delay: a timed access's; null: a debug access.
  tlm::tlm_response_status access(tlm::tlm_generic_payload& gp, sc_core::sc_time* delay);

  const std::string m_owner;
  const regs::Block m_block;
  const sc_core::sc_time m_cycle;
  const uint64_t m_max_bytes;
  const uint64_t m_columns;
  const uint64_t m_begin;
  std::vector<Register*> m_regs;
  std::vector<Register*> m_words;   // the single registers by (offset - m_begin) / 4
  std::vector<Register*> m_arrays;  // the array rows
  bool m_complete = false;
};

}  // namespace demvp::sc
