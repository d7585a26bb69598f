#include "top/top.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace demvp {

PlatformTop::PlatformTop(sc_core::sc_module_name name, const Config& cfg, const Assembly& assembly,
                         bool per_step, bool software_on_host,
                         std::function<bool()> stop_requested)
    : sc_core::sc_module(name), m_cfg(cfg), m_per_step(per_step) {
  if (software_on_host) m_assembly = assembly;  // the host's software run starts from it
  // One engine per board, each on its contiguous column range (section 6.1).
  m_engine = std::make_unique<hw::EngineSet>(cfg, assembly, cfg.platform.boards);
  make_record();
  make_host_memory();
  make_bus();
  sc::HostCpu::Params hp = host_params(software_on_host, stop_requested);
  for (int b = 0; b < cfg.platform.boards; ++b) add_board(b, hp, stop_requested);
  m_host = std::make_unique<sc::HostCpu>("host_cpu", hp);
  connect_engine();
  m_host->i_pci.bind(m_bus->t_masters);
  for (size_t b = 0; b < m_irq.size(); ++b) m_host->irq_i[b](*m_irq[b]);
}

// The SRAM record, one for the platform (the boards, the host's buffer, the read-back).
void PlatformTop::make_record() {
  const Config& cfg = m_cfg;
  m_record = std::make_unique<hw::SramRecord>(
      cfg.fpga.record_layout, m_engine->constants().fmt, std::min(cfg.fpga.slots, hw::kMaxSlots),
      static_cast<uint64_t>(std::max<int64_t>(cfg.scenario.particles - 1, 0)));
  if (static_cast<int>(m_record->bytes()) != sram_record_bytes(cfg))
    throw std::logic_error("the SRAM record of " + std::to_string(m_record->bytes()) +
                           " bytes disagrees with sram_record_bytes() = " + std::to_string(sram_record_bytes(cfg)));
  if (m_engine->max_id() > m_record->max_id())
    throw ConfigError("particle id " + std::to_string(m_engine->max_id()) + " exceeds scenario.particles - 1 = " +
                      std::to_string(cfg.scenario.particles - 1) + ", the largest the SRAM record carries");
  m_record_bytes = m_record->bytes();
  m_column_bytes = static_cast<uint64_t>(cfg.fpga.bram_capacity) * m_record_bytes;
}

bool PlatformTop::exchange_via_host() const {
  return m_cfg.platform.boards > 1 && m_cfg.platform.exchange == ExchangePath::host;
}

uint64_t PlatformTop::particle_bytes() const { return static_cast<uint64_t>(m_engine->columns()) * m_column_bytes; }

// The host's particle buffer: room for a full column per column (column k at k x the column's
// bytes), each column's records packed in the SRAM record's layout; then, with several boards
// exchanging through host memory, one buffer per edge lane (two per board), a column's bytes each.
void PlatformTop::make_host_memory() {
  const uint64_t lanes = exchange_via_host() ? 2 * static_cast<uint64_t>(m_cfg.platform.boards) : 0;
  const uint64_t host_bytes = particle_bytes() + lanes * m_column_bytes;
  m_hostmem = std::make_unique<sc::HostMemory>("host_memory", std::max<uint64_t>(host_bytes, 1u << 20));
  for (int k = 0; k < m_engine->columns(); ++k) {
    const hw::ColumnEngine& e = m_engine->part(m_engine->owner(k));
    const size_t n = static_cast<size_t>(e.population(k)) * m_record_bytes;
    if (n != 0) m_hostmem->dbg_write(static_cast<uint64_t>(k) * m_column_bytes, e.column_bytes(k), n);
  }
}

void PlatformTop::make_bus() {
  const PciConfig& pci = m_cfg.pci;
  m_bus = std::make_unique<sc::PciBus>("pci_bus", pci.bus_bandwidth, sc_core::sc_time(pci.transaction_overhead, sc_core::SC_SEC),
                                       static_cast<unsigned>(pci.burst_bytes));
  m_bus->i_targets.bind(m_hostmem->t_pci);
  m_bus->map(0, 0, m_hostmem->size_bytes());
}

// The host driver's parameters but the boards' windows and layouts (add_board).
sc::HostCpu::Params PlatformTop::host_params(bool software_on_host, const std::function<bool()>& stop_requested) {
  const Config& cfg = m_cfg;
  sc::HostCpu::Params hp;
  hp.steps = cfg.run.steps;
  hp.per_step = m_per_step;
  hp.interrupt_latency = sc_core::sc_time(cfg.host.interrupt_latency, sc_core::SC_SEC);
  hp.record_bytes = static_cast<int>(m_record_bytes);
  hp.host_column_bytes = m_column_bytes;
  hp.exchange_via_host = exchange_via_host();
  hp.exchange_buffer_base = particle_bytes();
  hp.exchange_slot_bytes = m_column_bytes;
  hp.board_clock_hz = cfg.fpga.fast_clock_hz;
  hp.pci_burst_bytes = static_cast<unsigned>(cfg.pci.burst_bytes);
  for (int k = 0; k < m_engine->columns(); ++k) hp.records.push_back(m_engine->population(k));  // the host's buffer
  hp.stop_requested = stop_requested;
  hp.step_barrier = [this] { m_engine->end_step(); };
  hp.delivered = [this](size_t board, int which, int64_t step) { in_flight(board, which, step); };
  if (software_on_host) {
    hp.software_config = &m_cfg;
    hp.software_assembly = &m_assembly;
  }
  return hp;
}

// Board b on its columns, in its PCI window (16 MB apart, or the window rounded up to 2^k), with
// its interrupt line; the host driver's copy of its window and layout.
void PlatformTop::add_board(int b, sc::HostCpu::Params& hp, const std::function<bool()>& stop_requested) {
  const std::vector<int>& first = m_engine->first();
  const int f = first[static_cast<size_t>(b)], n = first[static_cast<size_t>(b) + 1] - f;
  m_boards.push_back(std::make_unique<sc::Board>(("board" + std::to_string(b)).c_str(), m_cfg, m_engine->part(b),
                                                 *m_record, f, n, m_cfg.platform.boards == 1));
  sc::Board& bd = *m_boards.back();
  uint64_t stride = kBoardWindowStride;
  while (stride < bd.bridge().window_bytes()) stride *= 2;
  const uint64_t base = kBoardWindowBase + static_cast<uint64_t>(b) * stride;
  m_bus->i_targets.bind(bd.bridge().t_pci);
  m_bus->map(static_cast<unsigned>(1 + b), base, bd.bridge().window_bytes());
  bd.dma().i_pci.bind(m_bus->t_masters);
  hp.board_base.push_back(base);
  m_board_base.push_back(base);
  hp.layout.emplace_back(m_cfg, m_record_bytes, f, n);  // the driver's own copy of the layout
  m_irq.push_back(std::make_unique<sc_core::sc_signal<bool>>(("irq" + std::to_string(b)).c_str(), false));
  bd.irq_o(*m_irq.back());
  if (stop_requested) bd.control().set_stop_check(stop_requested);
  bd.interface_unit().set_load_hook([this, b](int k) { bram_loaded(b, k); });
}

// The engines' step boundary and movers go through the memories (step_boundary, carry_movers);
// the first step's halo copies come from the host's buffer.
void PlatformTop::connect_engine() {
  m_engine->set_step_end_hook([this] { step_boundary(); });
  m_engine->set_mover_path([this](int from, int to, int k, int side, std::vector<hw::Record>& recs) {
    carry_movers(from, to, k, side, recs);
  });
  m_engine->set_copy_halos(false);
  if (m_cfg.platform.boards > 1) deliver_halos(true);
}

}  // namespace demvp

namespace demvp {

void PlatformTop::set_boundary_hook(std::function<void(int64_t, bool)> f) {
  m_boundary_hooks.push_back(std::move(f));
  if (m_boundary_hooks.size() > 1) return;
  auto all = [this](int64_t steps, bool stopping) {
    for (auto& h : m_boundary_hooks) h(steps, stopping);
  };
  if (m_boards.size() == 1 && !m_per_step)
    m_boards[0]->control().set_step_hook(std::move(all));
  else
    m_host->on_boundary = std::move(all);
}

void PlatformTop::use_threads(int threads) {
  if (m_pool) throw std::logic_error("PlatformTop::use_threads: called twice");
  if (threads < 2) return;
  for (const Fault& f : m_faults)
    if (f.bram >= 0) return;
  m_pool = std::make_unique<hw::WorkPool>(threads);
  const bool one = m_boards.size() == 1;
  for (auto& b : m_boards) b->work_ahead(*m_pool, one ? std::function<void()>([this] { m_engine->end_step(); }) : nullptr);
}

// The step boundary's bytes: every board writes its columns' arrivals to SRAM and reads its
// neighbours' edge columns from its halo areas; then any fault due at this boundary.
void PlatformTop::step_boundary() {
  for (auto& b : m_boards) b->write_arrivals();
  if (m_boards.size() > 1) read_halos();
  for (Fault& f : m_faults)
    if (!f.done && f.side < 0 && f.step == m_engine->step()) inject(f);
}

// Board `b`'s neighbour edge column k (which: 0 the left one, 1 the right one), and the board
// that owns it.
namespace {
int halo_column(const sc::Board& b, int which) { return which == 0 ? b.first_column() - 1 : b.first_column() + b.columns(); }
}  // namespace

// The step boundary's part of the edge columns: the exchange delivered each one's kept records
// into the neighbour's halo area during the step; the arrivals it took in at the boundary follow
// them there (written by the board that owns the column, untimed like every board's own
// arrivals), and the neighbour's engine reads the whole column from its halo area.
void PlatformTop::read_halos() {
  for (auto& b : m_boards)
    for (int which = 0; which < 2; ++which) {
      const int k = halo_column(*b, which);
      if (k < 0 || k >= m_engine->columns()) continue;
      const size_t n = static_cast<size_t>(m_engine->population(k)), kept = static_cast<size_t>(m_engine->kept(k));
      copy_records(*m_boards[static_cast<size_t>(m_engine->owner(k))], k, kept, n - kept, *b, which);
      b->read_halo(which, n, m_halo_buf);
      b->engine().put_halo(k, m_halo_buf);
    }
}

void PlatformTop::deliver_halos(bool from_host) {
  const uint64_t rb = m_record_bytes;
  for (auto& b : m_boards)
    for (int which = 0; which < 2; ++which) {
      const int k = halo_column(*b, which);
      if (k < 0 || k >= m_engine->columns()) continue;
      const size_t n = static_cast<size_t>(m_engine->population(k));
      if (from_host) {  // the host's buffer, before the download
        m_bytes.resize(n * rb);
        m_hostmem->dbg_read(static_cast<uint64_t>(k) * m_column_bytes, m_bytes.data(), m_bytes.size());
        const auto [bank, offset] = b->halo_location(which);
        b->bank(bank).dbg_write(offset, m_bytes.data(), m_bytes.size());
      } else {
        copy_records(*m_boards[static_cast<size_t>(m_engine->owner(k))], k, 0, n, *b, which);
      }
      b->read_halo(which, n, m_halo_buf);
      b->engine().put_halo(k, m_halo_buf);
    }
}

// Records [from, from + n) of column k's SRAM area on board `src` into the same places of
// board `dst`'s halo area `which`.
void PlatformTop::copy_records(sc::Board& src, int k, size_t from, size_t n, sc::Board& dst, int which) {
  const uint64_t rb = m_record_bytes;
  m_bytes.resize(n * rb);
  const auto [sbank, soff] = src.column_location(k);
  src.bank(sbank).dbg_read(soff + from * rb, m_bytes.data(), m_bytes.size());
  const auto [dbank, doff] = dst.halo_location(which);
  dst.bank(dbank).dbg_write(doff + from * rb, m_bytes.data(), m_bytes.size());
}

// Movers from board `from` into column k of board `to`: written into that column's SRAM area
// after its kept records and the arrivals before them, and read back by the board that takes
// them in (untimed, as the arrivals within a board: their words were charged in the store that
// handed them over).
void PlatformTop::carry_movers(int from, int to, int k, int side, std::vector<hw::Record>& recs) {
  (void)from;
  sc::Board& d = *m_boards[static_cast<size_t>(to)];
  const hw::ColumnEngine& e = d.engine();
  const uint64_t rb = m_record_bytes;
  const size_t before = static_cast<size_t>(e.kept(k)) + (side == 1 ? e.waiting(k, 0) : 0);
  const size_t cap = static_cast<size_t>(m_cfg.fpga.bram_capacity);
  // Those past the column's capacity are dropped at the merge (and counted there).
  const size_t n = before >= cap ? 0 : std::min(recs.size(), cap - before);
  m_bytes.resize(n * rb);
  m_record->pack_column(recs.data(), n, m_bytes.data());
  const auto [bank, offset] = d.column_location(k);
  d.bank(bank).dbg_write(offset + before * rb, m_bytes.data(), m_bytes.size());
  d.bank(bank).dbg_read(offset + before * rb, m_bytes.data(), m_bytes.size());
  std::vector<hw::Record> read;
  m_record->unpack_column(m_bytes.data(), n, read);
  for (size_t i = 0; i < n; ++i) {
    read[i].id = recs[i].id;  // the identity is the simulator's (docs/record-layout.md)
    recs[i] = read[i];
  }
}

// An edge column has landed in `board`'s halo area `which`: a fault due on that lane in this
// step flips its bit there, as if on the way.
void PlatformTop::in_flight(size_t board, int which, int64_t step) {
  for (Fault& f : m_faults) {
    if (f.done || f.side < 0 || f.step != step + 1) continue;
    const int dst = f.side == 0 ? f.board - 1 : f.board + 1;
    if (dst != static_cast<int>(board) || which != (f.side == 0 ? 1 : 0)) continue;
    const auto [bank, offset] = m_boards[board]->halo_location(which);
    flip_bit(m_boards[board]->bank(bank), offset + f.offset, f.bit);
    watch_fault(f, static_cast<int>(board), bank, offset + f.offset);
    const sc::Board& src = *m_boards[static_cast<size_t>(f.board)];
    const int k = f.side == 0 ? src.first_column() : src.first_column() + src.columns() - 1;
    note_hit(f, k, f.offset, m_engine->kept(k));  // the kept records are what the exchange carries
  }
}

void PlatformTop::watch_fault(Fault& f, int board, int bank, uint64_t offset) {
  f.watch_board = board;
  f.watch_bank = bank;
  f.watch = m_boards[static_cast<size_t>(board)]->bank(bank).watch(offset);
}

int PlatformTop::fault_read(const Fault& f) {
  if (!f.done || f.watch < 0) return -1;
  return m_boards[static_cast<size_t>(f.watch_board)]->bank(f.watch_bank).watch_state(f.watch) ==
                 sc::SramBank::kRead
             ? 1
             : 0;
}

void PlatformTop::flip_bit(sc::SramBank& bank, uint64_t offset, int bit) {
  uint8_t byte = 0;
  bank.dbg_read(offset, &byte, 1);
  byte = static_cast<uint8_t>(byte ^ (1u << bit));
  bank.dbg_write(offset, &byte, 1);
}

// A fault landed at byte `in_area` of column k's records, of which the first `records` are
// real: the record and particle it hit, if any.
void PlatformTop::note_hit(Fault& f, int k, uint64_t in_area, int records) {
  f.done = true;
  f.column = k;
  if (k < 0) return;
  const uint64_t r = in_area / m_record_bytes;
  if (r < static_cast<uint64_t>(records)) {
    f.record = static_cast<int64_t>(r);
    f.id = m_engine->part(m_engine->owner(k)).column_ids(k)[r];
  }
}

void PlatformTop::add_fault(const Fault& f) {
  if (m_pool && f.bram >= 0) throw std::logic_error("PlatformTop::add_fault: a block-RAM fault after use_threads");
  if (f.side >= 0 && (f.board + (f.side == 0 ? -1 : 1) < 0 || f.board + (f.side == 0 ? -1 : 1) >= boards()))
    throw ConfigError("--inject-fault exchange=" + std::to_string(f.board) + (f.side == 0 ? ".left" : ".right") +
                      ": board " + std::to_string(f.board) + " has no neighbour on that side; allowed: " +
                      (boards() < 2 ? std::string("none (one board exchanges nothing)")
                                    : "0.right .. " + std::to_string(boards() - 2) + ".right, 1.left .. " +
                                          std::to_string(boards() - 1) + ".left"));
  if (f.bram >= 0) {
    if (m_engine->constants().fmt.w != 16 || m_cfg.fpga.slot_policy == SlotPolicy::nearest)
      throw ConfigError("--inject-fault bram=: the block RAM's word layout is modelled for fpga.word_bits = 16 and "
                        "fpga.slot_policy = sector or first only; allowed: those settings");
    const uint64_t slot_bytes = static_cast<uint64_t>(m_cfg.fpga.bram_capacity) * bram_record_bytes();
    if (f.offset >= slot_bytes)
      throw ConfigError("--inject-fault offset=" + std::to_string(f.offset) + " in a block RAM: allowed: 0 .. " +
                        std::to_string(slot_bytes - 1) + " (fpga.bram_capacity records of " +
                        std::to_string(bram_record_bytes()) + " bytes)");
  }
  if (f.side >= 0 && f.offset >= m_column_bytes)
    throw ConfigError("--inject-fault offset=" + std::to_string(f.offset) + " in an edge column: allowed: 0 .. " +
                      std::to_string(m_column_bytes - 1) + " (fpga.bram_capacity records of " +
                      std::to_string(m_record_bytes) + " bytes)");
  m_faults.push_back(f);
}

uint64_t PlatformTop::bram_record_bytes() const {
  const hw::Constants& k = m_engine->constants();
  return 2ull * static_cast<uint64_t>(k.fmt.w) *
         static_cast<uint64_t>(hw::bram_entries_per_particle(std::min(m_cfg.fpga.slots, hw::kMaxSlots), k.fmt.w, 0));
}

namespace {
// Bit `bit` of a 16-bit two's-complement word held sign-extended in v.
void flip16(int32_t& v, int bit) { v = static_cast<int16_t>(static_cast<uint16_t>(v) ^ (1u << bit)); }
}  // namespace

// A column has just been loaded into a block-RAM slot of `board`: a block-RAM fault due there
// in this step flips its bit in the record the slot holds (the engine's copy is what the slot
// holds), in the paper's word order (sc_models/engine/record.hpp): x, y, theta, vx, vy, omega,
// Fx, Fy, M, the type flag, the 32-bit identity, then per slot its reference, normal and shear
// force. A reference that then names no particle empties its slot (counted, as from SRAM).
void PlatformTop::bram_loaded(int board, int k) {
  for (Fault& f : m_faults) {
    if (f.done || f.bram < 0 || f.board != board) continue;
    const hw::ColumnEngine& e = m_engine->part(board);
    if (f.step != e.step() + 1 || m_boards[static_cast<size_t>(board)]->bram(f.bram).column() != k) continue;
    f.done = true;
    f.column = k;
    const uint64_t rb = bram_record_bytes();
    const uint64_t r = f.offset / rb;
    if (r >= static_cast<uint64_t>(e.population(k))) continue;
    std::vector<hw::Record> recs = e.column(k);
    hw::Record& rec = recs[r];
    f.record = static_cast<int64_t>(r);
    f.id = rec.id;
    const int word = static_cast<int>(f.offset % rb) / 2, bit = static_cast<int>(f.offset % 2) * 8 + f.bit;
    static const char* const kWords[] = {"x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "m"};
    int32_t* const fields[] = {&rec.x, &rec.y, &rec.theta, &rec.vx, &rec.vy, &rec.w, &rec.fx, &rec.fy, &rec.m};
    const int slots = std::min(m_cfg.fpga.slots, hw::kMaxSlots);
    const std::string at = " bit " + std::to_string(bit);
    if (word < 9) {
      flip16(*fields[word], bit);
      f.field = kWords[word] + at;
    } else if (word == 9) {
      rec.type = static_cast<uint16_t>(rec.type ^ (1u << bit));
      f.field = "type" + at;
    } else if (word < 12) {
      f.field = "identity" + at + " (the simulator keeps identities: no effect)";
    } else if (word < 12 + 3 * slots) {
      const int sl = (word - 12) / 3, part = (word - 12) % 3;
      hw::Slot& slot = rec.slots[static_cast<size_t>(sl)];
      const std::string name = "slot " + std::to_string(sl) + (part == 0 ? " reference" : part == 1 ? " fn" : " fs");
      if (slot.state == hw::SlotState::empty) {
        f.field = name + at + " (an empty slot: no effect)";
      } else if (part == 0) {
        slot.id = (slot.id & ~0xffffu) | ((slot.id ^ (1u << bit)) & 0xffffu);
        f.field = name + at;
      } else {
        int32_t v = part == 1 ? slot.fn : slot.fs;
        flip16(v, bit);
        if (part == 1) slot.fn = v;
        else slot.fs = v;
        f.field = name + at;
      }
    } else {
      f.field = "unused bits (no effect)";
    }
    m_engine->part(board).put_column(k, recs);
  }
}

void PlatformTop::inject(Fault& f) {
  sc::Board& b = *m_boards[static_cast<size_t>(f.board)];
  flip_bit(b.bank(f.bank), f.offset, f.bit);
  watch_fault(f, f.board, f.bank, f.offset);
  uint64_t in_area = 0;
  const int k = b.column_at(f.bank, f.offset, in_area);
  note_hit(f, k, in_area, k < 0 ? 0 : m_engine->population(k));
}

// The host's buffer after the read-back, unpacked into the engine: what the report, the
// state file and the final outputs show is what came back over PCI.
void PlatformTop::adopt_readback() {
  const hw::SramRecord& record = *m_record;
  std::vector<uint8_t> buf;
  std::vector<hw::Record> recs;
  for (int k = 0; k < m_engine->columns(); ++k) {
    const size_t n = static_cast<size_t>(m_engine->population(k));
    buf.resize(n * m_record_bytes);
    m_hostmem->dbg_read(static_cast<uint64_t>(k) * m_column_bytes, buf.data(), buf.size());
    record.unpack_column(buf.data(), n, recs);
    m_engine->put_column(k, recs);
  }
}

void PlatformTop::debug_read(uint64_t address, uint8_t* data, size_t bytes) {
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(address);
  gp.set_data_ptr(data);
  gp.set_data_length(static_cast<unsigned>(bytes));
  gp.set_streaming_width(static_cast<unsigned>(bytes));
  const unsigned got = m_host->i_pci->transport_dbg(gp);
  if (got != bytes)
    throw std::logic_error("debug read of " + std::to_string(bytes) + " bytes at 0x" + std::to_string(address) +
                           " returned " + std::to_string(got));
}

const hw::EngineView& PlatformTop::observed(bool before_download) {
  if (!m_view) m_view = std::make_unique<hw::ColumnsView>(*m_engine);
  const uint64_t rb = m_record_bytes;
  for (int k = 0; k < m_engine->columns(); ++k) {
    const std::vector<hw::Record>& e = m_engine->column(k);
    m_bytes.resize(e.size() * rb);
    // Before the simulation starts the bus has no address map yet: the memories are read
    // directly (the same bytes).
    const bool direct = sc_core::sc_get_status() == sc_core::SC_ELABORATION;
    if (before_download) {
      const uint64_t at = static_cast<uint64_t>(k) * m_column_bytes;
      if (direct) m_hostmem->dbg_read(at, m_bytes.data(), m_bytes.size());
      else debug_read(at, m_bytes.data(), m_bytes.size());
    } else {
      const int b = m_engine->owner(k);
      sc::Board& bd = *m_boards[static_cast<size_t>(b)];
      const auto [bank, offset] = bd.column_location(k);
      if (direct) bd.bank(bank).dbg_read(offset, m_bytes.data(), m_bytes.size());
      else debug_read(m_board_base[static_cast<size_t>(b)] + bd.bridge().bank_base(static_cast<unsigned>(bank)) + offset,
                      m_bytes.data(), m_bytes.size());
    }
    std::vector<hw::Record>& v = m_view->column_buffer(k);
    m_record->unpack_column(m_bytes.data(), e.size(), v);
    for (size_t i = 0; i < v.size(); ++i) {
      v[i].id = e[i].id;
      v[i].dist = e[i].dist;
      v[i].touch = e[i].touch;
    }
  }
  return *m_view;
}

void PlatformTop::checkpoint(Archive& ar) {
  ar.expect(static_cast<int64_t>(m_boards.size()), "boards");
  m_engine->checkpoint(ar);
  m_hostmem->checkpoint(ar);
  m_bus->checkpoint(ar);
  for (auto& b : m_boards) b->checkpoint(ar);
  m_host->checkpoint(ar);
  // The banks' contents are the engine's columns at the boundary (the arrivals written), and
  // the neighbours' edge columns.
  if (ar.is_loading()) {
    for (auto& b : m_boards) b->write_all();
    if (m_boards.size() > 1) deliver_halos(false);
  }
}

}  // namespace demvp
