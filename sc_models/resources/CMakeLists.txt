# Resource model: pure C++, header-only.
add_library(demvp_resources INTERFACE)
target_include_directories(demvp_resources INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
