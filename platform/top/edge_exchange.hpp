// The edge columns and the movers between boards at the step boundary (section 6.1, Eq. 6; Fig.
// 11): what each board's halo areas hold of its neighbours' edge columns, and the records that
// cross from one board's column into a neighbour board's.
//
// The timed part of the exchange is the host driver's during the step (HostCpu: each edge
// column's kept records over PCI, through host memory or board to board, into the neighbour's
// halo area, while the boards run). This module is the untimed rest, through the banks' debug
// paths, at the boundary where the platform is quiescent:
//  - the arrivals a column took in at the boundary, written after its kept records into the
//    neighbour's halo area (untimed like every board's own arrivals, Board::write_arrivals);
//  - the movers into a neighbour board's column, written into that column's SRAM area and read
//    back from there (their words were charged in the store that handed them over);
//  - at construction, and on a restart, each halo area's whole column (from the host's buffer
//    before the download, else from the owner's SRAM).
// Every board's engine then reads its neighbours' edge columns from its halo areas.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <systemc>

#include "engine/engine_set.hpp"
#include "engine/sram_record.hpp"
#include "modules/board.hpp"
#include "modules/host_memory.hpp"

namespace demvp {

class EdgeExchange : public sc_core::sc_module {
 public:
  // The boards in their order on the columns; `column_bytes`: a host-buffer column's bytes
  // (column k at k x column_bytes); `capacity`: records a column's SRAM area holds.
  EdgeExchange(sc_core::sc_module_name name, hw::EngineSet& engine, std::vector<sc::Board*> boards,
               sc::HostMemory& host, const hw::SramRecord& record, uint64_t column_bytes, int capacity);

  // The neighbours' edge columns, whole, into every board's halo areas and engine: from the
  // host's buffer (`from_host`, before the download: the host holds every column) or from the
  // owner's SRAM (a restart).
  void deliver_halos(bool from_host);
  // The step boundary's bytes: every board writes its columns' arrivals to SRAM (Board::
  // write_arrivals), and with several boards reads its neighbours' edge columns (read_halos).
  void step_boundary();
  // The step boundary's part: each edge column's arrivals follow its kept records into the
  // neighbour's halo area, and the neighbour's engine reads the whole column from there.
  void read_halos();
  // Movers into column k of board `to` (side 0: from its left neighbour, 1: from its right):
  // written after the column's kept records and the arrivals before them, read back from there.
  // Those past the column's capacity are not written (the merge drops and counts them).
  void carry_movers(int to, int k, int side, std::vector<hw::Record>& recs);

 private:
  // Records [from, from + n) of column k's SRAM area on board `src` into the same places of
  // board `dst`'s halo area `which`.
  void copy_records(sc::Board& src, int k, size_t from, size_t n, sc::Board& dst, int which);
  // Board `b`'s neighbour edge column (which: 0 the left one, 1 the right one).
  static int halo_column(const sc::Board& b, int which);

  hw::EngineSet& m_engine;
  std::vector<sc::Board*> m_boards;
  sc::HostMemory& m_host;
  const hw::SramRecord& m_record;
  const uint64_t m_record_bytes, m_column_bytes;
  const size_t m_capacity;
  std::vector<uint8_t> m_bytes;
  std::vector<hw::Record> m_halo_buf;
};

}  // namespace demvp
