#include "modules/board.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace demvp::sc {

Board::Board(sc_core::sc_module_name name, const FpgaConfig& f, const SramConfig& sram,
             const PciConfig& pci, hw::ColumnEngine& engine, const hw::SramRecord& record,
             int first_column, int columns, bool owns_step_end)
    : sc_core::sc_module(name),
      irq_o("irq_o"),
      m_engine(engine),
      m_record(record),
      m_first(first_column),
      m_ncols(columns) {
  m_layout = ColumnLayout(f, sram, m_record.bytes(), first_column, columns);
  m_column_bytes = m_layout.column_bytes;
  const int per_bank = m_layout.columns_per_bank;
  // The first two column areas of bank 0 hold the neighbours' edge columns.
  if (per_bank < 1 || columns + 2 > per_bank * sram.banks)
    throw ConfigError(std::string(basename()) + " needs " + std::to_string(columns) +
                      " columns (+2 for its neighbours' edge columns) but one board's SRAM holds " +
                      std::to_string(std::max(0, per_bank) * sram.banks) +
                      " (sram.banks x sram.bank_bytes / (fpga.bram_capacity x " +
                      std::to_string(m_record.bytes()) + " bytes of the " +
                      hw::to_string(m_record.layout()) + " record), Eq. 9)");
  std::vector<SramBank*> banks;
  for (int i = 0; i < sram.banks; ++i) {
    m_banks.push_back(std::make_unique<SramBank>(("bank" + std::to_string(i)).c_str(), sram));
    banks.push_back(m_banks.back().get());
  }
  // The register window follows the banks, whatever their size, and holds the column table.
  m_bridge = std::make_unique<PciBridge>("bridge", sram, pci, m_layout.regs_offset(),
                                         regs::window_bytes(columns));
  for (int i = 0; i < sram.banks; ++i)
    m_bridge->i_bank[static_cast<size_t>(i)].bind(m_banks[static_cast<size_t>(i)]->t_host);
  m_dma = std::make_unique<DmaEngine>("dma", pci);
  m_dma->bind_banks(banks);

  for (int i = 0; i < kBramSlots; ++i)
    m_brams.push_back(std::make_unique<BlockRam>(("bram" + std::to_string(i)).c_str(), f.bram_capacity));
  build_units(f, banks);
  ControlUnit::Units u;
  for (auto& b : m_brams) u.block_rams.push_back(b.get());
  u.contact_checks = m_ccus;
  u.force_update = m_fu;
  u.movement_update = m_mu;
  u.interface = m_ifu;
  u.write_back = m_wb;
  m_control = std::make_unique<ControlUnit>("control_unit", f.fast_clock_hz, engine, u, first_column,
                                            columns, owns_step_end, f.schedule);
  // The host's registers: the bridge's register window goes to the register file, which forwards
  // the control unit's block and drives the board's interrupt line.
  RegisterFile::Sources rs;
  rs.dma = m_dma.get();
  rs.banks = banks;
  rs.columns = columns;
  rs.records = [this](int k) { return m_work->population(m_first + k); };
  rs.stored_in_step = [this](int k) { return m_control->stored_in_step(k); };
  rs.stored_event = &m_control->stored_event();
  m_regs = std::make_unique<RegisterFile>("registers", f.fast_clock_hz, std::move(rs));
  m_bridge->i_regs.bind(m_regs->t_regs);
  m_regs->i_control.bind(m_control->t_regs);
  m_control->irq_o(m_done_irq);
  m_regs->done_i(m_done_irq);
  m_regs->irq_o(irq_o);
}

// The unit table's units: the built_first rows, then the others, each row's replicas in order;
// m_units keeps the table's order. The FSM's units are found by their role.
void Board::build_units(const FpgaConfig& fpga, const std::vector<SramBank*>& banks) {
  const std::vector<UnitSpec>& table = unit_table();
  UnitContext ctx{
      fpga, m_engine, m_record, banks, {}, [this](int k) { return column_location(k); }, nullptr};
  for (auto& b : m_brams) ctx.slots.push_back(b.get());
  std::vector<std::vector<Unit>> rows(table.size());
  for (const bool first : {true, false})
    for (size_t r = 0; r < table.size(); ++r) {
      const UnitSpec& s = table[r];
      if (s.built_first != first) continue;
      const int n = s.count(fpga);
      for (int i = 0; i < n; ++i) {
        const std::string idx = s.replicas ? std::to_string(i) : "";
        Unit u{&s, i, s.name + idx, s.make(ctx, s.module + idx, clock_hz(fpga, s.clock))};
        if (s.role == FsmRole::write_back) ctx.write_back = dynamic_cast<WriteBackUnit*>(u.unit.get());
        rows[r].push_back(std::move(u));
      }
    }
  for (auto& row : rows)
    for (Unit& u : row) m_units.push_back(std::move(u));
  auto as = [](const Unit& u, auto* typed) {
    if (!typed) throw std::logic_error("unit table: " + u.name + " has the wrong type for its FSM role");
    return typed;
  };
  for (const Unit& u : m_units) switch (u.spec->role) {
      case FsmRole::contact_check: m_ccus.push_back(as(u, dynamic_cast<ContactCheckUnit*>(u.unit.get()))); break;
      case FsmRole::force_update: m_fu = as(u, dynamic_cast<ForceUpdateUnit*>(u.unit.get())); break;
      case FsmRole::movement_update: m_mu = as(u, dynamic_cast<MovementUpdateUnit*>(u.unit.get())); break;
      case FsmRole::interface: m_ifu = as(u, dynamic_cast<InterfaceUnit*>(u.unit.get())); break;
      case FsmRole::write_back: m_wb = as(u, dynamic_cast<WriteBackUnit*>(u.unit.get())); break;
      case FsmRole::none: break;
    }
  if (!m_fu || !m_mu || !m_ifu || !m_wb)
    throw std::logic_error("unit table: a unit of the FSM is missing");
}

void Board::work_ahead(hw::WorkPool& pool, std::function<void()> end_step, bool halves) {
  hw::BoardWork::Io io;
  // The interface unit's bytes (InterfaceUnit::read_column / write_column) on the debug path:
  // the timed units charge the time when they replay the load or store. A buffer per thread:
  // the pool's threads take the halves of the board's steps in turn. An empty column reads no
  // bytes (its area's page may be allocated by the other half's store meanwhile).
  auto outside = [this](int k, int bank) {
    return std::logic_error(std::string(basename()) + ": column " + std::to_string(k) + " lies outside bank " +
                            std::to_string(bank));
  };
  io.read = [this, outside](int k) {
    thread_local std::vector<uint8_t> bytes;
    const size_t n = static_cast<size_t>(m_engine.population(k));
    const auto [bank, offset] = column_location(k);
    const uint8_t* src = n == 0 ? nullptr
                                : m_banks[static_cast<size_t>(bank)]->dbg_read_view(
                                      offset, n * m_record.bytes(), bytes);
    if (n != 0 && !src) throw outside(k, bank);
    m_engine.load_column(k, src, m_record);
  };
  io.write = [this, outside](int k) {
    if (!m_engine.keeps_bytes()) return;  // the store wrote the column's area (SramColumns)
    thread_local std::vector<uint8_t> bytes;
    const size_t n = static_cast<size_t>(m_engine.population(k)) * m_record.bytes();
    const uint8_t* const src = m_engine.column_bytes(k);
    const auto [bank, offset] = column_location(k);
    if (!m_banks[static_cast<size_t>(bank)]->dbg_write_with(offset, n, bytes, [&](uint8_t* dst) {
          if (n != 0) std::memcpy(dst, src, n);  // an empty column's bytes are no pointer
        }))
      throw outside(k, bank);
  };
  io.end_step = std::move(end_step);
  m_work_ahead =
      std::make_unique<hw::BoardWork>(pool, m_engine, m_first, m_ncols, std::move(io), halves);
  m_work = m_work_ahead.get();
  for (Unit& u : m_units) u.unit->set_work_source(*m_work);
  m_control->set_work_source(*m_work);
}

// The board's column areas as the engine's byte store. Reads are the debug path's, not noted as
// the hardware's; a store's write is the interface unit's (FPGA side, or the debug path of the
// work computed ahead: both noted as written), the others the debug path's.
class Board::SramColumns final : public hw::ColumnEngine::ByteStore {
 public:
  explicit SramColumns(Board& b) : m_b(b) {}
  const uint8_t* read(int k, size_t bytes, std::vector<uint8_t>& scratch) const override {
    const auto [bank, offset] = area(k, bytes);
    scratch.resize(bytes);
    if (!m_b.m_banks[static_cast<size_t>(bank)]->dbg_read(offset, scratch.data(), bytes))
      throw outside(k, bank);
    return scratch.data();
  }
  void write(int k, size_t at, size_t bytes, bool hardware,
             const std::function<void(uint8_t*)>& fill) override {
    thread_local std::vector<uint8_t> buf;
    const auto [bank, offset] = area(k, at + bytes);
    SramBank& s = *m_b.m_banks[static_cast<size_t>(bank)];
    bool ok = true;
    if (!hardware) {
      buf.resize(bytes);
      fill(buf.data());
      ok = s.dbg_write(offset + at, buf.data(), bytes);
    } else if (m_b.m_work_ahead) {
      ok = s.dbg_write_with(offset + at, bytes, buf, fill);
    } else {
      ok = s.fpga_write_with(offset + at, bytes, buf, fill);
    }
    if (!ok) throw outside(k, bank);
  }

 private:
  std::pair<int, uint64_t> area(int k, size_t bytes) const {
    if (k < m_b.m_first || k >= m_b.m_first + m_b.m_ncols || bytes > m_b.m_column_bytes)
      throw std::logic_error(std::string(m_b.basename()) + ": " + std::to_string(bytes) +
                             " bytes of column " + std::to_string(k) +
                             " are not in one of its column areas");
    return m_b.column_location(k);
  }
  std::logic_error outside(int k, int bank) const {
    return std::logic_error(std::string(m_b.basename()) + ": column " + std::to_string(k) +
                            " lies outside bank " + std::to_string(bank));
  }
  Board& m_b;
};

void Board::SramColumnsDeleter::operator()(SramColumns* p) const { delete p; }

void Board::keep_columns_in_sram(bool on) {
  if (on && !m_sram_columns) m_sram_columns.reset(new SramColumns(*this));
  m_engine.set_byte_store(on ? m_sram_columns.get() : nullptr);
}

void Board::enable_signals() {
  for (Unit& u : m_units) u.unit->enable_signals(true);
  for (auto& b : m_brams) b->enable_signals(true);
}

void Board::write_arrivals() {
  if (!m_engine.keeps_bytes()) return;  // the arrivals were written there (SramColumns)
  const size_t rb = m_record.bytes();
  for (int k = m_first; k < m_first + m_ncols; ++k) {
    const size_t n = static_cast<size_t>(m_engine.population(k));
    const size_t kept = static_cast<size_t>(m_engine.kept(k));
    if (n <= kept) continue;
    const auto [bank, offset] = column_location(k);
    m_banks[static_cast<size_t>(bank)]->dbg_write(offset + kept * rb, m_engine.column_bytes(k) + kept * rb, (n - kept) * rb);
  }
}

// The neighbour's edge column (which: 0 the left one, 1 the right one), its `records` records as
// its halo area holds them: the kept records the exchange delivered, then the arrivals.
void Board::read_halo(int which, size_t records, std::vector<hw::Record>& out) {
  const size_t rb = m_record.bytes();
  const auto [bank, offset] = halo_location(which);
  m_buf.resize(records * rb);
  m_banks[static_cast<size_t>(bank)]->dbg_read(offset, m_buf.data(), m_buf.size());
  m_banks[static_cast<size_t>(bank)]->note_read(offset, m_buf.size());
  m_record.unpack_column(m_buf.data(), records, out);
}

int Board::column_at(int bank, uint64_t offset, uint64_t& in_area) const {
  for (int k = m_first; k < m_first + m_ncols; ++k) {
    const auto [kb, ko] = column_location(k);
    if (kb == bank && offset >= ko && offset < ko + m_column_bytes) {
      in_area = offset - ko;
      return k;
    }
  }
  return -1;
}

void Board::write_all() {
  if (!m_engine.keeps_bytes()) return;  // the engine's columns are the SRAM's (SramColumns)
  const size_t rb = m_record.bytes();
  for (int k = m_first; k < m_first + m_ncols; ++k) {
    const size_t n = static_cast<size_t>(m_engine.population(k)) * rb;
    if (n == 0) continue;
    const auto [bank, offset] = column_location(k);
    m_banks[static_cast<size_t>(bank)]->dbg_write(offset, m_engine.column_bytes(k), n);
  }
}

}  // namespace demvp::sc

namespace demvp::sc {

void Board::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_first), "first column of the board");
  ar.expect(static_cast<int64_t>(m_ncols), "columns of the board");
  ar.expect(static_cast<int64_t>(m_banks.size()), "SRAM banks");
  ar.expect(static_cast<int64_t>(m_ccus.size()), "contact check units");
  for (auto& b : m_banks) b->checkpoint(ar);
  m_bridge->checkpoint(ar);
  m_regs->checkpoint(ar);
  m_dma->checkpoint(ar);
  for (auto& r : m_brams) r->checkpoint(ar);
  ar.expect(static_cast<int64_t>(m_units.size()), "units of the FPGA");
  for (Unit& u : m_units) u.unit->checkpoint(ar);  // the unit table's order
  m_control->checkpoint(ar);
}

}  // namespace demvp::sc
