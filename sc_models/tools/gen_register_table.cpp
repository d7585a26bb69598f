// Prints docs/architecture.md's register table from the register map
// (sc_models/modules/board_registers.hpp):
//   build/release/sc_models/gen_register_table                 the table alone
//   build/release/sc_models/gen_register_table --doc docs/architecture.md > new.md
//                                                               the document, its table regenerated
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "cli/front_end.hpp"
#include "modules/register_doc.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  std::string doc;
  const demvp::cli::Program program{
      "gen_register_table", "[--doc FILE]",
      "Prints the board's register table (offset, name, access, reset value, meaning) from the\n"
      "register map, sc_models/modules/board_registers.hpp, as Markdown on stdout; with --doc the\n"
      "document FILE with the table between its marker lines regenerated.",
      {"gen_register_table", "gen_register_table --doc docs/architecture.md > architecture.md.new"},
      {},
      false};
  po::options_description desc("options");
  desc.add_options()("doc", po::value(&doc), "a Markdown file holding the table between its marker lines");
  return demvp::cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    if (doc.empty()) {
      std::cout << demvp::sc::regs::markdown_table();
    } else {
      std::ifstream in(doc, std::ios::binary);
      if (!in) throw demvp::cli::UsageError("--doc '" + doc + "': cannot be read");
      std::ostringstream ss;
      ss << in.rdbuf();
      if (in.bad()) throw std::runtime_error("--doc '" + doc + "': read failed");
      try {
        std::cout << demvp::sc::regs::with_table(ss.str());
      } catch (const std::runtime_error& e) {
        throw demvp::cli::UsageError("--doc '" + doc + "': " + e.what());
      }
    }
    return std::cout.flush() ? 0 : 1;
  });
}
