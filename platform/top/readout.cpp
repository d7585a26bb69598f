#include "top/readout.hpp"

#include <stdexcept>
#include <string>

namespace demvp {

MemoryReadout::MemoryReadout(hw::EngineSet& engine, std::vector<sc::Board*> boards, std::vector<uint64_t> board_base,
                             sc::HostMemory& host_memory, sc::HostCpu& host, const hw::SramRecord& record,
                             uint64_t column_bytes)
    : m_engine(engine),
      m_boards(std::move(boards)),
      m_board_base(std::move(board_base)),
      m_hostmem(host_memory),
      m_host(host),
      m_record(record),
      m_record_bytes(record.bytes()),
      m_column_bytes(column_bytes) {}

// The host's buffer after the read-back, unpacked into the engine: what the report, the
// state file and the final outputs show is what came back over PCI.
void MemoryReadout::adopt_readback() {
  const hw::SramRecord& record = m_record;
  std::vector<uint8_t> buf;
  std::vector<hw::Record> recs;
  for (int k = 0; k < m_engine.columns(); ++k) {
    const size_t n = static_cast<size_t>(m_engine.population(k));
    buf.resize(n * m_record_bytes);
    m_hostmem.dbg_read(static_cast<uint64_t>(k) * m_column_bytes, buf.data(), buf.size());
    record.unpack_column(buf.data(), n, recs);
    m_engine.put_column(k, recs);
  }
}

void MemoryReadout::debug_read(uint64_t address, uint8_t* data, size_t bytes) {
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(address);
  gp.set_data_ptr(data);
  gp.set_data_length(static_cast<unsigned>(bytes));
  gp.set_streaming_width(static_cast<unsigned>(bytes));
  const unsigned got = m_host.i_pci->transport_dbg(gp);
  if (got != bytes)
    throw std::logic_error("debug read of " + std::to_string(bytes) + " bytes at 0x" + std::to_string(address) +
                           " returned " + std::to_string(got));
}

const hw::EngineView& MemoryReadout::observed(bool before_download) {
  if (!m_view) m_view = std::make_unique<hw::ColumnsView>(m_engine);
  const uint64_t rb = m_record_bytes;
  for (int k = 0; k < m_engine.columns(); ++k) {
    const std::vector<hw::Record>& e = m_engine.column(k);
    m_bytes.resize(e.size() * rb);
    // Before the simulation starts the bus has no address map yet: the memories are read
    // directly (the same bytes).
    const bool direct = sc_core::sc_get_status() == sc_core::SC_ELABORATION;
    if (before_download) {
      const uint64_t at = static_cast<uint64_t>(k) * m_column_bytes;
      if (direct) m_hostmem.dbg_read(at, m_bytes.data(), m_bytes.size());
      else debug_read(at, m_bytes.data(), m_bytes.size());
    } else {
      const int b = m_engine.owner(k);
      sc::Board& bd = *m_boards[static_cast<size_t>(b)];
      const auto [bank, offset] = bd.column_location(k);
      if (direct) bd.bank(bank).dbg_read(offset, m_bytes.data(), m_bytes.size());
      else debug_read(m_board_base[static_cast<size_t>(b)] + bd.bridge().bank_base(static_cast<unsigned>(bank)) + offset,
                      m_bytes.data(), m_bytes.size());
    }
    std::vector<hw::Record>& v = m_view->column_buffer(k);
    m_record.unpack_column(m_bytes.data(), e.size(), v);
    for (size_t i = 0; i < v.size(); ++i) {
      v[i].id = e[i].id;
      v[i].dist = e[i].dist;
      v[i].touch = e[i].touch;
    }
  }
  return *m_view;
}

}  // namespace demvp
