// libFuzzer target: the command line's --set parser (apply_override), one assignment a line
// applied to the defaults, then the same checks as the file target (tests/fuzz/fuzz_checks.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  demvp::fuzz::check_overrides(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
