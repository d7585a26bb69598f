// libFuzzer target: the initialisation file parser (parse_config_text), validate, the
// print_config round trip and, for small scenarios, the generators (tests/fuzz/fuzz_checks.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  demvp::fuzz::check_config_text(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
