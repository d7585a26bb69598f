#include "modules/register_file.hpp"

#include <stdexcept>
#include <string>

namespace demvp::sc {

namespace {
// The control unit's block, forwarded unchanged.
constexpr uint64_t kControlBegin = regs::block_begin(regs::Block::control_unit);
constexpr uint64_t kControlEnd = regs::block_end(regs::Block::control_unit);
bool forwarded(uint64_t a) { return a >= kControlBegin && a < kControlEnd; }
}  // namespace

RegisterFile::RegisterFile(sc_core::sc_module_name name, double clock_hz, Sources sources)
    : sc_core::sc_module(name),
      t_regs("t_regs"),
      i_control("i_control"),
      done_i("done_i"),
      irq_o("irq_o"),
      m_src(std::move(sources)),
      m_bank(this->name(), regs::Block::register_file, sc_core::sc_time(1.0 / clock_hz, sc_core::SC_SEC), 0,
             m_src.columns) {
  if (!m_src.dma || m_src.banks.empty() || static_cast<int>(m_src.banks.size()) > regs::kMaxBanks ||
      !m_src.records || !m_src.stored_in_step)
    throw std::invalid_argument(std::string(this->name()) + ": a DMA engine, 1 to " +
                                std::to_string(regs::kMaxBanks) + " banks and the column sources are needed");
  auto irq_changes = [this](uint32_t, sc_core::sc_time&) { m_irq_change.notify(sc_core::SC_ZERO_TIME); };
  r_irq_status.on_read([this] { return irq_status(); }).on_write([this](uint32_t v, sc_core::sc_time& delay) {
    write_irq_status(v, delay);
  });
  r_irq_enable.on_write(irq_changes);
  r_done_cycles_lo.on_read([this] { return static_cast<uint32_t>(m_done_cycles); });
  r_done_cycles_hi.on_read([this] { return static_cast<uint32_t>(m_done_cycles >> 32); });
  r_columns.on_read([this] { return static_cast<uint32_t>(m_src.columns); });
  r_bank_request.on_write([this](uint32_t v, sc_core::sc_time&) { request_banks(v); });
  r_bank_release.on_write([this](uint32_t v, sc_core::sc_time&) { release_banks(v); });
  r_bank_grant.on_read([this] { return bank_grant(); });
  r_dma_ctrl.on_write([this](uint32_t v, sc_core::sc_time&) { start_dma(v); });
  r_dma_status.on_read([this] {
    return (m_src.dma->busy() ? 1u : 0u) | (m_src.dma->last_status() != tlm::TLM_OK_RESPONSE ? 2u : 0u);
  });
  r_dma_done.on_read([this] { return static_cast<uint32_t>(m_src.dma->jobs_done()); });
  r_column_records.on_read([this](uint64_t k) { return static_cast<uint32_t>(m_src.records(static_cast<int>(k))); });
  r_column_stored.on_read(
      [this](uint64_t k) { return static_cast<uint32_t>(m_src.stored_in_step(static_cast<int>(k)) + 1); });
  m_bank.complete();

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
  if (forwarded(gp.get_address())) i_control->b_transport(gp, delay);  // its checks, its time
  else m_bank.b_transport(gp, delay);
}

unsigned RegisterFile::transport_dbg(tlm::tlm_generic_payload& gp) {
  return forwarded(gp.get_address()) ? i_control->transport_dbg(gp) : m_bank.transport_dbg(gp);
}

uint32_t RegisterFile::irq_status() const { return m_status | (done_i.read() ? regs::kIrqDone : 0u); }

uint32_t RegisterFile::bank_grant() const {
  uint32_t g = 0;
  for (size_t i = 0; i < m_src.banks.size(); ++i)
    if (m_src.banks[i]->owner() == Owner::host) g |= 1u << i;
  return g;
}

// The register has cleared the latched causes written as 1; the done cause is the control
// unit's level: clearing it is the control unit's acknowledge.
void RegisterFile::write_irq_status(uint32_t v, sc_core::sc_time& delay) {
  if ((v & regs::kIrqDone) && done_i.read()) forward_ack(delay);
  m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

// Each bank's own protocol: granted now if free, else queued behind the FPGA in request order;
// the grant latches irq_bank(i).
void RegisterFile::request_banks(uint32_t v) {
  for (size_t i = 0; i < m_src.banks.size(); ++i)
    if ((v & (1u << i)) && !(m_bank_pending & (1u << i)) && !m_src.banks[i]->request_or_queue(Owner::host))
      m_bank_pending |= 1u << i;
}

void RegisterFile::release_banks(uint32_t v) {
  for (size_t i = 0; i < m_src.banks.size(); ++i)
    if ((v & (1u << i)) && m_src.banks[i]->owner() == Owner::host) m_src.banks[i]->release(Owner::host);
}

// DMA_CTRL has stored v; with the start bit, the job the registers describe is queued.
void RegisterFile::start_dma(uint32_t v) {
  if (!(v & regs::kDmaStart)) return;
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
}

// Acknowledging the done cause is the control unit's acknowledge (CTRL bit 1), written on the
// chip.
void RegisterFile::forward_ack(sc_core::sc_time& delay) {
  uint32_t v = regs::kCtrlAck;
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(regs::kCtrl.offset);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  i_control->b_transport(gp, delay);
  if (gp.is_response_error())
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": the control unit refused the acknowledge").c_str());
}

void RegisterFile::latch(uint32_t causes) {
  m_status |= causes;
  m_irq_change.notify(sc_core::SC_ZERO_TIME);
}

void RegisterFile::watch_done() {
  if (done_i.read()) m_done_cycles = sc_core::sc_time_stamp().value() / m_bank.cycle().value();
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
