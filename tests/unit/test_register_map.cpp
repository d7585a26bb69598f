// The board's register map (sc_models/modules/board_registers.hpp) and the table printed from it
// (sc_models/modules/register_doc.hpp): the committed table in docs/architecture.md is the
// generator's; the generator's table has a row per register and per reserved gap, each with the
// row's offset, access and reset value; the window and the blocks follow from the rows.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "modules/register_doc.hpp"

namespace regs = demvp::sc::regs;

namespace {

std::string architecture_md() {
  std::ifstream in(DEMVP_SOURCE_DIR "/docs/architecture.md", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(RegisterMap, CommittedTableMatchesGenerator) {
  const std::string doc = architecture_md();
  ASSERT_FALSE(doc.empty()) << "docs/architecture.md is missing";
  EXPECT_TRUE(regs::with_table(doc) == doc)
      << "the register table in docs/architecture.md differs from sc_models/modules/board_registers.hpp: run "
         "`build/<dir>/sc_models/gen_register_table --doc docs/architecture.md > /tmp/a.md && "
         "mv /tmp/a.md docs/architecture.md` and commit it";
}

TEST(RegisterMap, CheckSeesAChangedRow) {
  // The comparison above would notice a row edited by hand, a row missing, and a table without
  // its markers.
  const std::string doc = architecture_md();
  std::string edited = doc;
  const std::string row = "| 0x014 | IRQ_ENABLE | R/W | 0x1 |";
  const size_t at = edited.find(row);
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, row.size(), "| 0x014 | IRQ_ENABLE | R/W | 0x0 |");
  EXPECT_FALSE(regs::with_table(edited) == edited);
  EXPECT_TRUE(regs::with_table(edited) == doc);
  std::string missing = doc;
  const size_t line = missing.find("| 0x040 | DMA_LENGTH |");
  ASSERT_NE(line, std::string::npos);
  missing.erase(line, missing.find('\n', line) + 1 - line);
  EXPECT_FALSE(regs::with_table(missing) == missing);
  EXPECT_THROW(regs::with_table("# no table here\n"), std::runtime_error);
}

TEST(RegisterMap, TableHasEveryRow) {
  const std::string t = regs::markdown_table();
  for (const regs::RegSpec& r : regs::kMap) {
    const std::string name = std::string(r.name) + (r.is_array() ? "[k]" : "");
    EXPECT_NE(t.find("| " + regs::hex(r.offset, 3) + (r.is_array() ? " + 8k" : "") + " | " + name + " | "),
              std::string::npos)
        << r.name;
  }
  EXPECT_NE(t.find("| 0x000 | CTRL | W (reads 0) | 0x0 | refused |"), std::string::npos);
  EXPECT_NE(t.find("| 0x004 | STEPS | R/W | 0x1 | sets the value |"), std::string::npos);
  EXPECT_NE(t.find("| 0x010 | IRQ_STATUS | R, W1C | 0x0 | refused |"), std::string::npos);
  EXPECT_NE(t.find("| 0x024 | BANK_REQUEST | W | - | refused |"), std::string::npos);
  EXPECT_NE(t.find("| 0x050 .. 0x0FC | | | | | reserved"), std::string::npos);
}

TEST(RegisterMap, NamesOffsetsAndWindow) {
  // The host driver's names are the rows' (a name no row has does not compile: regs::spec).
  EXPECT_EQ(regs::kCtrl.offset, 0x000u);
  EXPECT_EQ(regs::kIrqStatus.offset, 0x010u);
  EXPECT_EQ(regs::kDmaDone.offset, 0x04Cu);
  EXPECT_EQ(regs::kColumnRecords.at(3), 0x118u);
  EXPECT_EQ(regs::kColumnStored.at(3), 0x11Cu);
  EXPECT_EQ(&regs::spec("BANK_GRANT"), &regs::kBankGrant);
  EXPECT_THROW(regs::spec("NO_SUCH"), std::logic_error);
  // The control unit's block is what the register file forwards.
  EXPECT_EQ(regs::block_begin(regs::Block::control_unit), 0x000u);
  EXPECT_EQ(regs::block_end(regs::Block::control_unit), 0x010u);
  EXPECT_EQ(regs::block_begin(regs::Block::register_file), 0x010u);
  EXPECT_EQ(regs::block_end(regs::Block::register_file, 3), 0x118u);
  // The window: the column table's end rounded up to a power of two, at least 4 KB.
  EXPECT_EQ(regs::window_bytes(0), 0x1000u);
  EXPECT_EQ(regs::window_bytes(480), 0x1000u);  // 0x100 + 480 x 8 = 0x1000
  EXPECT_EQ(regs::window_bytes(481), 0x2000u);
  EXPECT_EQ(regs::window_bytes(600), 0x2000u);
  // Which rows take a debug write: those whose write only stores.
  int stores = 0;
  for (const regs::RegSpec& r : regs::kMap) stores += r.access == regs::Access::rw;
  EXPECT_EQ(stores, 6);  // STEPS and the DMA descriptor's five
}
