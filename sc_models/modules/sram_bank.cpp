#include "modules/sram_bank.hpp"

#include "modules/memory_payload.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace demvp::sc {

using sc_core::sc_time;

const char* to_string(Owner who) {
  switch (who) {
    case Owner::none: return "none";
    case Owner::host: return "host";
    case Owner::fpga: return "fpga";
  }
  return "?";
}

namespace {
constexpr unsigned side_index(Owner who) { return who == Owner::fpga ? 1u : 0u; }
}  // namespace

SramBank::SramBank(sc_core::sc_module_name name, const SramConfig& p)
    : sc_module(name),
      t_host("t_host"),
      s_owner("s_owner", static_cast<int>(Owner::host)),
      m_word_bytes(p.word_bits / 8 <= 0 ? 4u : static_cast<unsigned>(p.word_bits / 8)),
      m_access_time(p.access_ns, sc_core::SC_NS),
      m_mem(static_cast<uint64_t>(p.bank_bytes)) {
  if (p.word_bits / 8 <= 0) {
    SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": word_bits = " + std::to_string(p.word_bits) +
                               " < 8, using 32-bit words").c_str());
  }
  t_host.register_b_transport(this, &SramBank::b_transport);
  t_host.register_transport_dbg(this, &SramBank::transport_dbg);
  SC_METHOD(trace_owner);
  sensitive << m_owner_changed;
}

bool SramBank::valid_side(Owner who, const char* what) const {
  if (who == Owner::host || who == Owner::fpga) return true;
  SC_REPORT_ERROR(msg_type, (std::string(name()) + ": " + what + " by Owner::none").c_str());
  return false;
}

void SramBank::grant(Owner who) {
  m_owner = who;
  ++m_stats[side_index(who)].grants;
  m_granted.notify();
  m_owner_changed.notify();
}

void SramBank::request(Owner who) {
  if (!valid_side(who, "request")) return;
  const auto kind = sc_core::sc_get_current_process_handle().proc_kind();
  if (must_wait(who) && kind != sc_core::SC_THREAD_PROC_ && kind != sc_core::SC_CTHREAD_PROC_) {
    ++m_stats[side_index(who)].requests;
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": request(" + to_string(who) +
                               ") would block outside an SC_THREAD; use request_or_queue()").c_str());
    return;
  }
  if (request_or_queue(who)) return;
  while (m_owner != who) sc_core::wait(m_granted);
}

// `who` neither holds the bank nor may take it now (the other side holds it, or someone queued).
bool SramBank::must_wait(Owner who) const {
  return m_owner != who && (m_owner != Owner::none || !m_waiting.empty());
}

// Counts the request; true if `who` holds the bank now (it did, or it was free and nobody queued).
bool SramBank::take_if_free(Owner who) {
  ++m_stats[side_index(who)].requests;
  if (must_wait(who)) return false;
  if (m_owner != who) grant(who);
  return true;
}

bool SramBank::request_or_queue(Owner who) {
  if (!valid_side(who, "request")) return false;
  if (take_if_free(who)) return true;
  if (std::find(m_waiting.begin(), m_waiting.end(), who) == m_waiting.end()) {
    m_waiting.push_back(who);
    m_waiting_since[side_index(who)] = sc_core::sc_time_stamp();
  }
  return false;
}

bool SramBank::try_request(Owner who) { return valid_side(who, "try_request") && take_if_free(who); }

void SramBank::release(Owner who) {
  if (m_owner != who) {
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": release(" + to_string(who) +
                               ") but the owner is " + to_string(m_owner)).c_str());
    return;
  }
  if (m_waiting.empty()) {
    m_owner = Owner::none;
    m_owner_changed.notify();
    return;
  }
  const Owner next = m_waiting.front();
  m_waiting.pop_front();
  m_stats[side_index(next)].wait_time += sc_core::sc_time_stamp() - m_waiting_since[side_index(next)];
  grant(next);
}

void SramBank::trace_owner() { s_owner.write(static_cast<int>(m_owner)); }

uint64_t SramBank::words_spanned(uint64_t offset, uint64_t bytes) const {
  if (bytes == 0) return 0;
  return (offset + bytes - 1) / m_word_bytes - offset / m_word_bytes + 1;
}

sc_time SramBank::word_time(uint64_t bytes) const {
  const uint64_t words = (bytes + m_word_bytes - 1) / m_word_bytes;
  return m_access_time * static_cast<double>(words);
}

sc_time SramBank::side_access(Owner side, uint64_t bytes, bool write) {
  if (!valid_side(side, "access")) return sc_core::SC_ZERO_TIME;
  if (m_owner != side) {
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": " + to_string(side) + " access of " +
                               std::to_string(bytes) + " bytes while the owner is " +
                               to_string(m_owner)).c_str());
  }
  SideStats& st = m_stats[side_index(side)];
  (write ? st.bytes_written : st.bytes_read) += bytes;
  return word_time(bytes);
}

bool SramBank::valid_access(Owner side, uint64_t offset, uint64_t bytes, const char* what) const {
  if (!valid_side(side, what)) return false;
  if (m_owner != side || !m_mem.contains(offset, bytes)) {
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": " + to_string(side) + " " + what + " of " +
                               std::to_string(bytes) + " bytes at " + std::to_string(offset) +
                               (m_owner != side ? " without owning the bank" : " out of range")).c_str());
    return false;
  }
  return true;
}

bool SramBank::read(Owner side, uint64_t offset, void* dst, uint64_t bytes) const {
  if (!valid_access(side, offset, bytes, "read")) return false;
  touched(offset, bytes, kRead);
  m_mem.read(offset, static_cast<uint8_t*>(dst), bytes);
  return true;
}

bool SramBank::write(Owner side, uint64_t offset, const void* src, uint64_t bytes) {
  if (!valid_access(side, offset, bytes, "write")) return false;
  touched(offset, bytes, kWritten);
  m_mem.write(offset, static_cast<const uint8_t*>(src), bytes);
  return true;
}

const uint8_t* SramBank::read_view(Owner side, uint64_t offset, uint64_t bytes,
                                   std::vector<uint8_t>& buf) const {
  if (valid_access(side, offset, bytes, "read")) return view_range(offset, bytes, buf);
  buf.resize(bytes);
  return buf.data();
}

const uint8_t* SramBank::view_range(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const {
  touched(offset, bytes, kRead);
  if (SparseMemory::in_one_page(offset, bytes)) return m_mem.view(offset);
  buf.resize(bytes);
  m_mem.read(offset, buf.data(), bytes);
  return buf.data();
}

const uint8_t* SramBank::dbg_read_view(uint64_t offset, uint64_t bytes, std::vector<uint8_t>& buf) const {
  if (!m_mem.contains(offset, bytes)) return nullptr;
  return view_range(offset, bytes, buf);
}

bool SramBank::dbg_read(uint64_t offset, void* dst, uint64_t bytes) const {
  return m_mem.read_checked(offset, dst, bytes);
}

bool SramBank::dbg_write(uint64_t offset, const void* src, uint64_t bytes) {
  return m_mem.write_checked(offset, src, bytes);
}

const SramBank::SideStats& SramBank::stats(Owner side) const { return m_stats[side_index(side)]; }

void SramBank::b_transport(tlm::tlm_generic_payload& gp, sc_time& delay) {
  const uint64_t addr = gp.get_address();
  const uint64_t len = gp.get_data_length();
  const tlm::tlm_response_status check = check_payload(m_mem, gp);
  if (check != tlm::TLM_OK_RESPONSE) {
    gp.set_response_status(check);
    return;
  }
  if (m_owner != Owner::host) {
    // The board refuses host cycles to a bank the FPGA holds; the driver sees a failed access.
    gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  SideStats& st = m_stats[side_index(Owner::host)];
  touched(addr, len, gp.is_read() ? kRead : kWritten);
  const Moved moved = move_payload(m_mem, gp);
  st.bytes_read += moved.read;
  st.bytes_written += moved.written;
  delay += m_access_time * static_cast<double>(words_spanned(addr, len));
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

int SramBank::watch(uint64_t offset) {
  const int n = m_watches.load();
  if (n >= kWatches) return -1;
  m_watch_at[static_cast<size_t>(n)] = offset;
  m_watch_state[static_cast<size_t>(n)].store(kPending);
  m_watches.store(n + 1, std::memory_order_release);
  return n;
}

unsigned int SramBank::transport_dbg(tlm::tlm_generic_payload& gp) { return debug_payload(m_mem, gp); }

}  // namespace demvp::sc

namespace demvp::sc {

void SramBank::checkpoint(Archive& ar) {
  if (!ar.is_loading() && !m_waiting.empty())
    throw std::logic_error(std::string(name()) + ": checkpoint while a side waits for the bank");
  int owner = static_cast<int>(m_owner);
  ar & owner & m_stats;
  if (ar.is_loading()) {
    if (owner < 0 || owner > static_cast<int>(Owner::fpga))
      throw ArchiveError("the checkpoint is corrupted (bank owner " + std::to_string(owner) + ")");
    m_owner = static_cast<Owner>(owner);
    m_owner_changed.notify(sc_core::SC_ZERO_TIME);
  }
}

}  // namespace demvp::sc
