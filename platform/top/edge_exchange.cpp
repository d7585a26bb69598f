#include "top/edge_exchange.hpp"

#include <algorithm>

namespace demvp {

EdgeExchange::EdgeExchange(sc_core::sc_module_name name, hw::EngineSet& engine, std::vector<sc::Board*> boards,
                           sc::HostMemory& host, const hw::SramRecord& record, uint64_t column_bytes, int capacity)
    : sc_core::sc_module(name),
      m_engine(engine),
      m_boards(std::move(boards)),
      m_host(host),
      m_record(record),
      m_record_bytes(record.bytes()),
      m_column_bytes(column_bytes),
      m_capacity(static_cast<size_t>(capacity)) {}

int EdgeExchange::halo_column(const sc::Board& b, int which) {
  return which == 0 ? b.first_column() - 1 : b.first_column() + b.columns();
}

void EdgeExchange::step_boundary() {
  for (sc::Board* b : m_boards) b->write_arrivals();
  if (m_boards.size() > 1) read_halos();
}

void EdgeExchange::read_halos() {
  for (sc::Board* b : m_boards)
    for (int which = 0; which < 2; ++which) {
      const int k = halo_column(*b, which);
      if (k < 0 || k >= m_engine.columns()) continue;
      const size_t n = static_cast<size_t>(m_engine.population(k)), kept = static_cast<size_t>(m_engine.kept(k));
      copy_records(*m_boards[static_cast<size_t>(m_engine.owner(k))], k, kept, n - kept, *b, which);
      b->read_halo(which, n, m_halo_buf);
      b->engine().put_halo(k, m_halo_buf);
    }
}

void EdgeExchange::deliver_halos(bool from_host) {
  for (sc::Board* b : m_boards)
    for (int which = 0; which < 2; ++which) {
      const int k = halo_column(*b, which);
      if (k < 0 || k >= m_engine.columns()) continue;
      const size_t n = static_cast<size_t>(m_engine.population(k));
      if (from_host) {
        m_bytes.resize(n * m_record_bytes);
        m_host.dbg_read(static_cast<uint64_t>(k) * m_column_bytes, m_bytes.data(), m_bytes.size());
        const auto [bank, offset] = b->halo_location(which);
        b->bank(bank).dbg_write(offset, m_bytes.data(), m_bytes.size());
      } else {
        copy_records(*m_boards[static_cast<size_t>(m_engine.owner(k))], k, 0, n, *b, which);
      }
      b->read_halo(which, n, m_halo_buf);
      b->engine().put_halo(k, m_halo_buf);
    }
}

void EdgeExchange::copy_records(sc::Board& src, int k, size_t from, size_t n, sc::Board& dst, int which) {
  const uint64_t rb = m_record_bytes;
  m_bytes.resize(n * rb);
  const auto [sbank, soff] = src.column_location(k);
  src.bank(sbank).dbg_read(soff + from * rb, m_bytes.data(), m_bytes.size());
  const auto [dbank, doff] = dst.halo_location(which);
  dst.bank(dbank).dbg_write(doff + from * rb, m_bytes.data(), m_bytes.size());
}

void EdgeExchange::carry_movers(int to, int k, int side, std::vector<hw::Record>& recs) {
  sc::Board& d = *m_boards[static_cast<size_t>(to)];
  const hw::ColumnEngine& e = d.engine();
  const uint64_t rb = m_record_bytes;
  const size_t before = static_cast<size_t>(e.kept(k)) + (side == 1 ? e.waiting(k, 0) : 0);
  const size_t n = before >= m_capacity ? 0 : std::min(recs.size(), m_capacity - before);
  m_bytes.resize(n * rb);
  m_record.pack_column(recs.data(), n, m_bytes.data());
  const auto [bank, offset] = d.column_location(k);
  d.bank(bank).dbg_write(offset + before * rb, m_bytes.data(), m_bytes.size());
  d.bank(bank).dbg_read(offset + before * rb, m_bytes.data(), m_bytes.size());
  std::vector<hw::Record> read;  // fresh records: the fields the SRAM record does not carry at their defaults
  m_record.unpack_column(m_bytes.data(), n, read);
  for (size_t i = 0; i < n; ++i) {
    read[i].id = recs[i].id;  // the identity is the simulator's (docs/record-layout.md)
    recs[i] = read[i];
  }
}

}  // namespace demvp
