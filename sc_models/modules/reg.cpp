#include "modules/reg.hpp"

#include <cstring>
#include <stdexcept>

namespace demvp::sc {

Register::Register(RegisterBank& bank, const regs::RegSpec& spec, uint32_t* storage)
    : m_spec(spec), m_storage(storage) {
  bank.add(this);
}

Register& Register::on_read(ReadFn f) {
  m_on_read = std::move(f);
  return *this;
}

Register& Register::on_read(std::function<uint32_t()> f) {
  m_on_read = [f = std::move(f)](uint64_t) { return f(); };
  return *this;
}

Register& Register::on_write(WriteFn f) {
  m_on_write = std::move(f);
  return *this;
}

uint32_t Register::read(uint64_t k) const {
  const uint32_t v = m_on_read ? m_on_read(k) : m_storage ? *m_storage : 0u;
  return v & m_spec.read_mask;
}

void Register::write(uint32_t v, sc_core::sc_time& delay) {
  if (m_storage) *m_storage = m_spec.access == regs::Access::w1c ? *m_storage & ~v : v;
  if (m_on_write) m_on_write(v, delay);
}

void Register::store(uint32_t v) { *m_storage = v; }

RegisterBank::RegisterBank(std::string owner, regs::Block block, sc_core::sc_time cycle, uint64_t max_bytes,
                           int columns)
    : m_owner(std::move(owner)),
      m_block(block),
      m_cycle(cycle),
      m_max_bytes(max_bytes),
      m_columns(columns < 0 ? 0 : static_cast<uint64_t>(columns)),
      m_begin(regs::block_begin(block)) {}

void RegisterBank::complete() {
  auto bad = [&](const std::string& what) { return std::logic_error(m_owner + ": register " + what); };
  if (m_complete) throw bad("bank completed twice");
  for (const regs::RegSpec& row : regs::kMap) {
    if (row.block != m_block) continue;
    int n = 0;
    for (const Register* r : m_regs) n += &r->spec() == &row;
    if (n != 1) throw bad(std::string(row.name) + " is declared " + std::to_string(n) + " times (once is right)");
  }
  for (Register* r : m_regs) {
    const regs::RegSpec& s = r->spec();
    if (s.block != m_block) throw bad(std::string(s.name) + " belongs to another block");
    const std::string n = s.name;
    if (regs::readable(s.access) && s.read_mask != 0 && !r->m_storage && !r->m_on_read)
      throw bad(n + " has nothing to read (no storage, no on_read)");
    if (regs::write_acts(s.access) != static_cast<bool>(r->m_on_write))
      throw bad(n + (r->m_on_write ? " acts on a write, which its row does not say" : " says a write acts: no on_write"));
    if ((s.access == regs::Access::rw || s.access == regs::Access::w1c) && !r->m_storage)
      throw bad(n + " keeps its value: no storage");
    if (s.access == regs::Access::w && r->m_storage) throw bad(n + " is write only: no storage");
    if (s.is_array() && (r->m_storage || regs::writable(s.access)))
      throw bad(n + ": an array is read only, its elements on_read's");
    if (s.is_array()) {
      m_arrays.push_back(r);
    } else {
      const size_t i = static_cast<size_t>((s.offset - m_begin) / 4);
      if (m_words.size() <= i) m_words.resize(i + 1, nullptr);
      m_words[i] = r;
    }
    if (r->m_storage) *r->m_storage = s.reset;
  }
  m_complete = true;
}

Register* RegisterBank::find(uint64_t a, uint64_t& k) const {
  if (a < m_begin) return nullptr;
  k = 0;
  const uint64_t i = (a - m_begin) / 4;
  if (i < m_words.size() && m_words[static_cast<size_t>(i)]) return m_words[static_cast<size_t>(i)];
  for (Register* r : m_arrays) {
    const regs::RegSpec& s = r->spec();
    if (a < s.offset || (a - s.offset) % s.stride != 0) continue;
    k = (a - s.offset) / s.stride;
    if (k < m_columns) return r;
  }
  return nullptr;
}

tlm::tlm_response_status RegisterBank::access(tlm::tlm_generic_payload& gp, sc_core::sc_time* delay) {
  if (!m_complete) throw std::logic_error(m_owner + ": register access before the bank is complete");
  const uint64_t a0 = gp.get_address();
  const uint64_t len = gp.get_data_length();
  if (len == 0 || len % 4 != 0 || a0 % 4 != 0 || (m_max_bytes != 0 && len > m_max_bytes))
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  if (gp.get_byte_enable_ptr() != nullptr) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  if (gp.get_streaming_width() < len) return tlm::TLM_BURST_ERROR_RESPONSE;
  const bool write = gp.is_write();
  if (!write && !gp.is_read()) return tlm::TLM_COMMAND_ERROR_RESPONSE;
  uint64_t k = 0;
  for (uint64_t o = 0; o < len; o += 4)
    if (!find(a0 + o, k)) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  for (uint64_t o = 0; o < len; o += 4) {
    const Register& r = *find(a0 + o, k);
    const bool allowed = !write ? regs::readable(r.spec().access)
                                : delay ? regs::writable(r.spec().access) : r.takes_debug_write();
    if (!allowed) return tlm::TLM_COMMAND_ERROR_RESPONSE;
  }
  if (delay) *delay += m_cycle * static_cast<double>(len / 4);
  unsigned char* data = gp.get_data_ptr();
  for (uint64_t o = 0; o < len; o += 4) {
    Register& r = *find(a0 + o, k);
    uint32_t v = 0;
    if (!write) {
      v = r.read(k);
      std::memcpy(data + o, &v, 4);
      continue;
    }
    std::memcpy(&v, data + o, 4);
    if (delay) r.write(v, *delay);
    else r.store(v);
  }
  return tlm::TLM_OK_RESPONSE;
}

}  // namespace demvp::sc
