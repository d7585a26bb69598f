// Writes docs/configuration.md from the parser's key table.
#include <iostream>
#include "config/config.hpp"
int main() { std::cout << demvp::config_reference_markdown(); }
