// Writes docs/configuration.md from the parser's key table:
//   build/.../software/gen_config_doc > docs/configuration.md
#include <iostream>

#include "config/config.hpp"

int main() {
  std::cout << demvp::configuration_doc();
  return std::cout ? 0 : 1;
}
