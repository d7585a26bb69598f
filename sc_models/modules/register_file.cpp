#include "modules/register_file.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "modules/control_unit.hpp"

namespace demvp::sc {

// The forwarded block is the control unit's map, word for word.
static_assert(regs::kCtrl == ControlUnit::kRegCtrl && regs::kSteps == ControlUnit::kRegSteps &&
              regs::kStatus == ControlUnit::kRegStatus && regs::kStep == ControlUnit::kRegStep &&
              regs::kControlEnd == ControlUnit::kRegBytes);

RegisterFile::RegisterFile(sc_core::sc_module_name name, double clock_hz, Sources sources)
    : sc_core::sc_module(name),
      t_regs("t_regs"),
      i_control("i_control"),
      done_i("done_i"),
      irq_o("irq_o"),
      m_src(std::move(sources)),
      m_cycle(sc_core::sc_time(1.0 / clock_hz, sc_core::SC_SEC)) {
  if (!m_src.dma || m_src.banks.empty() || static_cast<int>(m_src.banks.size()) > regs::kMaxBanks ||
      !m_src.records || !m_src.stored_in_step)
    throw std::invalid_argument(std::string(this->name()) + ": a DMA engine, 1 to " +
                                std::to_string(regs::kMaxBanks) + " banks and the column sources are needed");
  t_regs.register_b_transport(this, &RegisterFile::b_transport);
  t_regs.register_transport_dbg(this, &RegisterFile::transport_dbg);
  SC_METHOD(watch_done);
  sensitive << done_i;
  dont_initialize();
  if (m_src.stored_event) {
    SC_METHOD(watch_stores);
    sensitive << *m_src.stored_event;
    dont_initialize();
  }
  SC_METHOD(watch_dma);
  sensitive << m_src.dma->done_event();
  dont_initialize();
  SC_METHOD(watch_banks);
  for (SramBank* b : m_src.banks) sensitive << b->granted_event();
  dont_initialize();
  SC_METHOD(drive_irq);
  sensitive << m_irq_change;
}

void RegisterFile::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  if (gp.get_address() < regs::kControlEnd) {
    i_control->b_transport(gp, delay);  // its checks, its time
    return;
  }
  gp.set_response_status(access(gp, &delay));
}

unsigned RegisterFile::transport_dbg(tlm::tlm_generic_payload& gp) {
  if (gp.get_address() < regs::kControlEnd) return i_control->transport_dbg(gp);
  const tlm::tlm_response_status s = access(gp, nullptr);
  gp.set_response_status(s);
  return s == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
}

namespace {
bool own_register(uint64_t a, int columns) {
  if (a >= regs::kIrqStatus && a < regs::kOwnEnd) return true;
  return a >= regs::kColumnBase && a - regs::kColumnBase < regs::kColumnStride * static_cast<uint64_t>(columns);
}
}  // namespace

bool RegisterFile::readable(uint64_t a) const { return a != regs::kBankRequest && a != regs::kBankRelease; }

bool RegisterFile::writable(uint64_t a) const {
  switch (a) {
    case regs::kIrqStatus: case regs::kIrqEnable: case regs::kBankRequest: case regs::kBankRelease:
    case regs::kDmaPciLo: case regs::kDmaPciHi: case regs::kDmaLocalLo: case regs::kDmaLocalHi:
    case regs::kDmaLength:
    case regs::kDmaCtrl:
      return true;
    default:
      return false;
  }
}

// Whole aligned 32-bit words of existing registers, no byte enables, no streaming; a word the
// command does not apply to (a read of a write-only register, a write of a read-only one) is a
// command error. Nothing is done unless every word is valid.
tlm::tlm_response_status RegisterFile::access(tlm::tlm_generic_payload& gp, sc_core::sc_time* delay) {
  const uint64_t a0 = gp.get_address();
  const uint64_t len = gp.get_data_length();
  if (len == 0 || len % 4 != 0 || a0 % 4 != 0) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  if (gp.get_byte_enable_ptr() != nullptr) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  if (gp.get_streaming_width() < len) return tlm::TLM_BURST_ERROR_RESPONSE;
  const bool write = gp.is_write();
  if (!write && !gp.is_read()) return tlm::TLM_COMMAND_ERROR_RESPONSE;
  for (uint64_t o = 0; o < len; o += 4)
    if (!own_register(a0 + o, m_src.columns)) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  for (uint64_t o = 0; o < len; o += 4)
    if (write ? !writable(a0 + o) : !readable(a0 + o)) return tlm::TLM_COMMAND_ERROR_RESPONSE;
  if (delay) *delay += m_cycle * static_cast<double>(len / 4);
  unsigned char* data = gp.get_data_ptr();
  for (uint64_t o = 0; o < len; o += 4) {
    uint32_t v = 0;
    if (write) {
      std::memcpy(&v, data + o, 4);
      write_word(a0 + o, v, delay);
    } else {
      v = read_word(a0 + o);
      std::memcpy(data + o, &v, 4);
    }
  }
  return tlm::TLM_OK_RESPONSE;
}

uint32_t RegisterFile::read_word(uint64_t a) const {
  if (a >= regs::kColumnBase) {
    const int k = static_cast<int>((a - regs::kColumnBase) / regs::kColumnStride);
    if ((a - regs::kColumnBase) % regs::kColumnStride == 0) return static_cast<uint32_t>(m_src.records(k));
    return static_cast<uint32_t>(m_src.stored_in_step(k) + 1);
  }
  switch (a) {
    case regs::kIrqStatus: return m_status | (done_i.read() ? regs::kIrqDone : 0u);
    case regs::kIrqEnable: return m_enable;
    case regs::kDoneCyclesLo: return static_cast<uint32_t>(m_done_cycles);
    case regs::kDoneCyclesHi: return static_cast<uint32_t>(m_done_cycles >> 32);
    case regs::kColumns: return static_cast<uint32_t>(m_src.columns);
    case regs::kBankGrant: {
      uint32_t g = 0;
      for (size_t i = 0; i < m_src.banks.size(); ++i)
        if (m_src.banks[i]->owner() == Owner::host) g |= 1u << i;
      return g;
    }
    case regs::kDmaPciLo: return m_dma_pci_lo;
    case regs::kDmaPciHi: return m_dma_pci_hi;
    case regs::kDmaLocalLo: return m_dma_local_lo;
    case regs::kDmaLocalHi: return m_dma_local_hi;
    case regs::kDmaLength: return m_dma_length;
    case regs::kDmaCtrl: return m_dma_ctrl;
    case regs::kDmaStatus:
      return (m_src.dma->busy() ? 1u : 0u) | (m_src.dma->last_status() != tlm::TLM_OK_RESPONSE ? 2u : 0u);
    case regs::kDmaDone: return static_cast<uint32_t>(m_src.dma->jobs_done());
    default: return 0;
  }
}

void RegisterFile::write_word(uint64_t a, uint32_t v, sc_core::sc_time* delay) {
  switch (a) {
    case regs::kIrqStatus:
      m_status &= ~v;
      if ((v & regs::kIrqDone) && done_i.read()) forward_ack(delay);
      m_irq_change.notify(sc_core::SC_ZERO_TIME);
      break;
    case regs::kIrqEnable:
      m_enable = v;
      m_irq_change.notify(sc_core::SC_ZERO_TIME);
      break;
    case regs::kBankRequest:
      // Each bank's own protocol: granted now if free, else queued behind the FPGA in request
      // order; the grant latches irq_bank(i).
      for (size_t i = 0; i < m_src.banks.size(); ++i)
        if ((v & (1u << i)) && !(m_bank_pending & (1u << i)) && !m_src.banks[i]->request_or_queue(Owner::host))
          m_bank_pending |= 1u << i;
      break;
    case regs::kBankRelease:
      for (size_t i = 0; i < m_src.banks.size(); ++i)
        if ((v & (1u << i)) && m_src.banks[i]->owner() == Owner::host) m_src.banks[i]->release(Owner::host);
      break;
    case regs::kDmaPciLo: m_dma_pci_lo = v; break;
    case regs::kDmaPciHi: m_dma_pci_hi = v; break;
    case regs::kDmaLocalLo: m_dma_local_lo = v; break;
    case regs::kDmaLocalHi: m_dma_local_hi = v; break;
    case regs::kDmaLength: m_dma_length = v; break;
    case regs::kDmaCtrl: {
      m_dma_ctrl = v;
      if (!(v & regs::kDmaStart)) break;
      const uint64_t bank_bytes = m_src.banks[0]->size_bytes();
      DmaJob j;
      j.dir = (v & regs::kDmaToPci) ? DmaJob::from_board : DmaJob::to_board;
      j.bus_addr = (static_cast<uint64_t>(m_dma_pci_hi) << 32) | m_dma_pci_lo;
      const uint64_t local = (static_cast<uint64_t>(m_dma_local_hi) << 32) | m_dma_local_lo;
      j.bank = static_cast<unsigned>(local / bank_bytes);
      j.bank_offset = local % bank_bytes;
      j.bytes = m_dma_length;
      m_src.dma->start(j);
      ++m_jobs_queued;
      if (v & regs::kDmaIrq) m_irq_jobs.push_back(m_jobs_queued);
      break;
    }
    default: break;
  }
}

// Acknowledging the done cause is the control unit's acknowledge (its control register, bit 1),
// written on the chip.
void RegisterFile::forward_ack(sc_core::sc_time* delay) {
  uint32_t v = 2u;
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(regs::kCtrl);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  if (delay) i_control->b_transport(gp, *delay);
  else i_control->transport_dbg(gp);
  if (gp.is_response_error())
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": the control unit refused the acknowledge").c_str());
}

void RegisterFile::latch(uint32_t causes) {
  m_status |= causes;
  m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

void RegisterFile::watch_done() {
  if (done_i.read()) m_done_cycles = sc_core::sc_time_stamp().value() / m_cycle.value();
  m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

void RegisterFile::watch_stores() {
  const int64_t first = m_src.stored_in_step(0), last = m_src.stored_in_step(m_src.columns - 1);
  uint32_t c = 0;
  if (first >= 0 && first != m_seen_first) {
    m_seen_first = first;
    c |= regs::kIrqFirstStored;
  }
  if (last >= 0 && last != m_seen_last) {
    m_seen_last = last;
    c |= regs::kIrqLastStored;
  }
  if (c) latch(c);
}

void RegisterFile::watch_dma() {
  const uint64_t done = m_src.dma->jobs_done();
  uint32_t c = 0;
  while (!m_irq_jobs.empty() && done >= m_irq_jobs.front()) {
    m_irq_jobs.pop_front();
    c = regs::kIrqDma;
  }
  if (c) latch(c);
}

void RegisterFile::watch_banks() {
  uint32_t c = 0;
  for (size_t i = 0; i < m_src.banks.size(); ++i)
    if ((m_bank_pending & (1u << i)) && m_src.banks[i]->owner() == Owner::host) {
      m_bank_pending &= ~(1u << i);
      c |= regs::irq_bank(static_cast<int>(i));
    }
  if (c) latch(c);
}

void RegisterFile::drive_irq() {
  irq_o.write(((m_status | (done_i.read() ? regs::kIrqDone : 0u)) & m_enable) != 0);
}

void RegisterFile::checkpoint(Archive& ar) {
  if (!ar.is_loading() && (!m_irq_jobs.empty() || m_bank_pending != 0))
    throw std::logic_error(std::string(name()) + ": checkpoint with a DMA job or a bank request in flight");
  ar & m_status & m_enable & m_done_cycles & m_dma_pci_lo & m_dma_pci_hi & m_dma_local_lo & m_dma_local_hi & m_dma_length &
      m_dma_ctrl & m_jobs_queued & m_seen_first & m_seen_last;
  if (ar.is_loading()) m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace demvp::sc
