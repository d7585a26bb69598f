#include "modules/pci_bus.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "modules/transfer_time.hpp"

namespace demvp::sc {

using sc_core::sc_time;

PciBus::PciBus(sc_core::sc_module_name name, const PciConfig& p)
    : sc_module(name),
      t_masters("t_masters"),
      i_targets("i_targets"),
      s_owner("s_owner", -1),
      s_burst_bytes("s_burst_bytes", 0),
      m_bandwidth(p.bus_bandwidth > 0 ? p.bus_bandwidth : PciConfig{}.bus_bandwidth),
      m_overhead(p.transaction_overhead, sc_core::SC_SEC),
      m_burst_bytes(p.burst_bytes > 0 ? static_cast<unsigned>(p.burst_bytes) : 4096u) {
  if (p.bus_bandwidth <= 0 || p.burst_bytes <= 0) {
    SC_REPORT_ERROR(msg_type, (std::string(this->name()) +
                               ": bus_bandwidth and burst_bytes must be positive; using defaults").c_str());
  }
  t_masters.register_b_transport(this, &PciBus::b_transport);
  t_masters.register_transport_dbg(this, &PciBus::transport_dbg);
  SC_METHOD(trace_bus);
  sensitive << m_trace_event;
  dont_initialize();
}

void PciBus::map(unsigned target_port, uint64_t base, uint64_t size) {
  if (size == 0 || base + size < base) {
    SC_REPORT_ERROR(msg_type, (std::string(name()) + ": map(port " + std::to_string(target_port) +
                               "): empty or wrapping region").c_str());
    return;
  }
  for (const Region& r : m_map) {
    if (base < r.base + r.size && r.base < base + size) {
      SC_REPORT_ERROR(msg_type, (std::string(name()) + ": map(port " + std::to_string(target_port) +
                                 ") overlaps the region of port " + std::to_string(r.port)).c_str());
      return;
    }
  }
  m_map.push_back({target_port, base, size});
}

void PciBus::end_of_elaboration() {
  const unsigned ports = i_targets.size();
  m_target_ports = ports;
  for (const Region& r : m_map) {
    if (r.port >= ports) {
      SC_REPORT_ERROR(msg_type, (std::string(name()) + ": region mapped to port " +
                                 std::to_string(r.port) + " but only " + std::to_string(ports) +
                                 " targets are bound").c_str());
    }
  }
  m_master_stats.resize(std::max<size_t>(m_master_stats.size(), t_masters.size()));
}

sc_time PciBus::burst_time(uint64_t bytes) const {
  return m_overhead + transfer_time(bytes, m_bandwidth);
}

const PciBus::Region* PciBus::decode(uint64_t addr, uint64_t len) const {
  for (const Region& r : m_map) {
    if (addr >= r.base && addr - r.base < r.size && len <= r.size - (addr - r.base)) {
      return r.port < m_target_ports ? &r : nullptr;
    }
  }
  return nullptr;
}

PciBus::MasterStats& PciBus::stats_of(int master) {
  const size_t i = static_cast<size_t>(master);
  if (i >= m_master_stats.size()) m_master_stats.resize(i + 1);
  return m_master_stats[i];
}

const PciBus::MasterStats& PciBus::master_stats(unsigned master) const {
  static const MasterStats none;
  return master < m_master_stats.size() ? m_master_stats[master] : none;
}

sc_time PciBus::busy_time() const {
  return m_held ? m_busy_time + (sc_core::sc_time_stamp() - m_granted_at) : m_busy_time;
}

double PciBus::utilisation(sc_time over) const {
  return over > sc_core::SC_ZERO_TIME ? busy_time() / over : 0.0;
}

void PciBus::acquire() {
  if (!m_held && m_queue.empty()) {
    m_held = true;
    return;
  }
  const uint64_t ticket = m_next_ticket++;
  m_queue.push_back(ticket);
  while (m_held || m_queue.front() != ticket) sc_core::wait(m_bus_free);
  m_queue.pop_front();
  m_held = true;
}

void PciBus::release() {
  m_held = false;
  m_owner = -1;
  m_burst_in_flight = 0;
  m_trace_event.notify();
  if (!m_queue.empty()) m_bus_free.notify();
}

void PciBus::trace_bus() {
  s_owner.write(m_owner);
  s_burst_bytes.write(m_burst_in_flight);
}

void PciBus::b_transport(int master, tlm::tlm_generic_payload& gp, sc_time& delay) {
  // Masters synchronise before arbitration: the bus is shared, its order is real time.
  if (delay > sc_core::SC_ZERO_TIME) {
    sc_core::wait(delay);
    delay = sc_core::SC_ZERO_TIME;
  }
  MasterStats& ms = stats_of(master);
  ++ms.transactions;

  const uint64_t addr = gp.get_address();
  const uint64_t len = gp.get_data_length();
  const Region* region = decode(addr, len);
  if (region == nullptr) {
    ++ms.errors;
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const unsigned int streaming_width = gp.get_streaming_width();
  if (len > m_burst_bytes && gp.get_byte_enable_ptr() != nullptr) {
    ++ms.errors;  // a byte-enable pattern cannot be split across bursts
    gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    return;
  }
  if (streaming_width < len) {
    ++ms.errors;  // streaming (FIFO) transfers are not modelled on this bus
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }

  unsigned char* const data = gp.get_data_ptr();
  const uint64_t local = addr - region->base;
  uint64_t done = 0;
  do {
    const uint64_t n = std::min<uint64_t>(m_burst_bytes, len - done);
    const sc_time t_request = sc_core::sc_time_stamp();
    acquire();
    const sc_time t_granted = sc_core::sc_time_stamp();
    m_granted_at = t_granted;
    ms.wait_time += t_granted - t_request;
    m_owner = master;
    m_burst_in_flight = static_cast<unsigned>(n);
    m_trace_event.notify();

    gp.set_address(local + done);
    gp.set_data_ptr(data + done);
    gp.set_data_length(static_cast<unsigned int>(n));
    gp.set_streaming_width(static_cast<unsigned int>(n));
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_time target_delay = sc_core::SC_ZERO_TIME;
    i_targets[region->port]->b_transport(gp, target_delay);
    sc_core::wait(burst_time(n));

    m_busy_time += sc_core::sc_time_stamp() - t_granted;
    const bool ok = gp.is_response_ok();
    if (ok) {
      m_total_bytes += n;
      ms.bytes += n;
      ++ms.bursts;
    }
    release();
    if (target_delay > sc_core::SC_ZERO_TIME) sc_core::wait(target_delay);
    if (!ok) {
      ++ms.errors;
      break;
    }
    done += n;
  } while (done < len);

  gp.set_address(addr);
  gp.set_data_ptr(data);
  gp.set_data_length(static_cast<unsigned int>(len));
  gp.set_streaming_width(streaming_width);
}

unsigned int PciBus::transport_dbg(int /*master*/, tlm::tlm_generic_payload& gp) {
  const uint64_t addr = gp.get_address();
  const Region* region = decode(addr, gp.get_data_length());
  if (region == nullptr) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  gp.set_address(addr - region->base);
  const unsigned int n = i_targets[region->port]->transport_dbg(gp);
  gp.set_address(addr);
  return n;
}

}  // namespace demvp::sc

namespace demvp::sc {

void PciBus::checkpoint(Archive& ar) {
  if (!ar.is_loading() && (m_held || !m_queue.empty()))
    throw std::logic_error(std::string(name()) + ": checkpoint while the bus is in use");
  ar & m_total_bytes & m_busy_time & m_master_stats;
}

}  // namespace demvp::sc
