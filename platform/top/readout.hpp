// What the platform's memories hold of the particles, read by the host through the PCI bus's
// debug path (untimed: observing does not change the run's timing): the boards' SRAM, or before
// the download the host's own buffer. The periodic outputs (--vtk-every, --png-every,
// --debugger) show it; after the run the host's read-back replaces the engine's copy, so that
// the report, the state file and the final outputs show what came back over PCI.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/engine_set.hpp"
#include "engine/sram_record.hpp"
#include "modules/board.hpp"
#include "modules/host_cpu.hpp"
#include "modules/host_memory.hpp"

namespace demvp {

class MemoryReadout {
 public:
  // Board b's window at board_base[b] on the bus the host's port `host` reaches; the host's
  // buffer holds column k at k x column_bytes.
  MemoryReadout(hw::EngineSet& engine, std::vector<sc::Board*> boards, std::vector<uint64_t> board_base,
                sc::HostMemory& host_memory, sc::HostCpu& host, const hw::SramRecord& record, uint64_t column_bytes);

  // The particles as the memories hold them at this step boundary: the boards' SRAM, or
  // (`before_download`) the host's buffer. The identities, and the slots' distance fields the
  // SRAM record does not carry, are the engine's (docs/record-layout.md).
  const hw::EngineView& observed(bool before_download = false);
  // After the run: the records the host read back over PCI replace the engine's copy.
  void adopt_readback();

 private:
  void debug_read(uint64_t address, uint8_t* data, size_t bytes);

  hw::EngineSet& m_engine;
  std::vector<sc::Board*> m_boards;
  std::vector<uint64_t> m_board_base;
  sc::HostMemory& m_hostmem;
  sc::HostCpu& m_host;
  const hw::SramRecord& m_record;
  const uint64_t m_record_bytes, m_column_bytes;
  std::vector<uint8_t> m_bytes;
  std::unique_ptr<hw::ColumnsView> m_view;
};

}  // namespace demvp
