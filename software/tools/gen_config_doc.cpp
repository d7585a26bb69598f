// Writes docs/configuration.md from the parser's key table:
//   build/.../software/gen_config_doc > docs/configuration.md
#include <iostream>

#include "cli/front_end.hpp"
#include "config/config.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  const demvp::cli::Program program{
      "gen_config_doc", "",
      "Prints docs/configuration.md (every key of the initialisation file: section, name, default,\n"
      "allowed range, meaning) from the parser's own key table, on stdout.",
      {"gen_config_doc > docs/configuration.md"},
      {},
      false};
  po::options_description desc("options");
  return demvp::cli::run(program, desc, argc, argv, [](const po::variables_map&) {
    std::cout << demvp::configuration_doc();
    return std::cout.flush() ? 0 : 1;
  });
}
