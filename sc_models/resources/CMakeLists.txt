# Resource model: pure C++, header-only.
add_library(demvp_resources INTERFACE)
target_include_directories(demvp_resources INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# A design is priced from its FPGA settings (FpgaConfig, config/params/fpga.hpp).
target_link_libraries(demvp_resources INTERFACE demvp_config)
