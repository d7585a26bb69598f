#include "modules/dma_engine.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "modules/transfer_time.hpp"

namespace demvp::sc {

using sc_core::sc_time;

DmaEngine::DmaEngine(sc_core::sc_module_name name, const PciConfig& p)
    : sc_module(name),
      i_pci("i_pci"),
      s_busy("s_busy", false),
      m_bandwidth(p.dma_bandwidth > 0 ? p.dma_bandwidth : PciConfig{}.dma_bandwidth),
      m_burst_bytes(p.burst_bytes > 0 ? static_cast<unsigned>(p.burst_bytes) : 4096u) {
  if (p.dma_bandwidth <= 0 || p.burst_bytes <= 0) {
    SC_REPORT_ERROR(msg_type, (std::string(this->name()) +
                               ": dma_bandwidth and burst_bytes must be positive; using defaults").c_str());
  }
  SC_THREAD(worker);
}

void DmaEngine::bind_bank(unsigned index, SramBank& bank) {
  if (index >= m_banks.size()) m_banks.resize(index + 1, nullptr);
  m_banks[index] = &bank;
}

void DmaEngine::bind_banks(const std::vector<SramBank*>& banks) { m_banks = banks; }

void DmaEngine::start(const DmaJob& job) {
  m_queue.push_back(job);
  if (sc_core::sc_is_running()) m_job_queued.notify(sc_core::SC_ZERO_TIME);
}

void DmaEngine::fail(const DmaJob& job, const char* why) const {
  std::ostringstream msg;
  msg << name() << ": job " << (job.dir == DmaJob::to_board ? "to_board" : "from_board")
      << " bus 0x" << std::hex << job.bus_addr << std::dec << " bank " << job.bank << " offset "
      << job.bank_offset << " bytes " << job.bytes << " failed: " << why;
  SC_REPORT_WARNING(msg_type, msg.str().c_str());
}

void DmaEngine::worker() {
  for (;;) {
    while (m_queue.empty()) sc_core::wait(m_job_queued);
    const DmaJob job = m_queue.front();
    m_queue.pop_front();
    m_active = true;
    s_busy.write(true);
    const sc_time t0 = sc_core::sc_time_stamp();
    m_last_status = run(job);
    m_busy_time += sc_core::sc_time_stamp() - t0;
    m_active = false;
    ++m_jobs_done;
    if (m_last_status != tlm::TLM_OK_RESPONSE) ++m_jobs_failed;
    if (m_queue.empty()) s_busy.write(false);
    m_done.notify(sc_core::SC_ZERO_TIME);
  }
}

tlm::tlm_response_status DmaEngine::run(const DmaJob& job) {
  if (job.bank >= m_banks.size() || m_banks[job.bank] == nullptr) {
    fail(job, "no such bank bound to this engine");
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  SramBank& bank = *m_banks[job.bank];
  if (job.bank_offset > bank.size_bytes() || job.bytes > bank.size_bytes() - job.bank_offset) {
    fail(job, "range outside the bank");
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  bank.request(Owner::host);  // kept after the job: the caller hands the bank to the FPGA

  const bool to_board = job.dir == DmaJob::to_board;
  std::vector<unsigned char> buffer(std::min<uint64_t>(m_burst_bytes, job.bytes));
  tlm::tlm_generic_payload gp;
  for (uint64_t done = 0; done < job.bytes;) {
    const uint64_t n = std::min<uint64_t>(m_burst_bytes, job.bytes - done);
    const sc_time t_start = sc_core::sc_time_stamp();
    const sc_time local_time = bank.local_bus_access(n, to_board);
    if (!to_board) bank.read(Owner::host, job.bank_offset + done, buffer.data(), n);

    gp.set_command(to_board ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
    gp.set_address(job.bus_addr + done);
    gp.set_data_ptr(buffer.data());
    gp.set_data_length(static_cast<unsigned int>(n));
    gp.set_streaming_width(static_cast<unsigned int>(n));
    gp.set_byte_enable_ptr(nullptr);
    gp.set_byte_enable_length(0);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_time delay = sc_core::SC_ZERO_TIME;
    i_pci->b_transport(gp, delay);
    if (delay > sc_core::SC_ZERO_TIME) sc_core::wait(delay);
    if (gp.is_response_error()) {
      fail(job, gp.get_response_string().c_str());
      return gp.get_response_status();
    }
    if (to_board) bank.write(Owner::host, job.bank_offset + done, buffer.data(), n);

    // The local-bus side overlaps the PCI side through the FIFO; the rate cap bounds the burst.
    const sc_time floor = std::max(local_time, transfer_time(n, m_bandwidth));
    const sc_time elapsed = sc_core::sc_time_stamp() - t_start;
    if (elapsed < floor) sc_core::wait(floor - elapsed);
    m_bytes += n;
    done += n;
  }
  return tlm::TLM_OK_RESPONSE;
}

}  // namespace demvp::sc

namespace demvp::sc {

void DmaEngine::checkpoint(Archive& ar) {
  if (!ar.is_loading() && busy())
    throw std::logic_error(std::string(name()) + ": checkpoint with a DMA job in flight");
  int status = static_cast<int>(m_last_status);
  ar & m_jobs_done & m_jobs_failed & status & m_bytes & m_busy_time;
  if (ar.is_loading()) m_last_status = static_cast<tlm::tlm_response_status>(status);
}

}  // namespace demvp::sc
