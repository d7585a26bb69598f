# Hardware models. datapath and engine are pure C++ (no SystemC in the hot path); the SystemC
# modules, one per hardware block, build on them.
add_library(demvp_datapath
  datapath/fixed.cpp
  datapath/formats.cpp
)
target_include_directories(demvp_datapath PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_datapath PUBLIC demvp_software)

add_library(demvp_engine
  engine/column_engine.cpp
  engine/engine_set.cpp
  engine/sram_record.cpp
  engine/work_ahead.cpp
)
find_package(Threads REQUIRED)
target_include_directories(demvp_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_engine PUBLIC demvp_datapath demvp_software Threads::Threads)

# docs/record-layout.md's tables are this tool's output: the record it prints is the engine's.
add_executable(sram_record_table tools/sram_record_table.cpp)
target_link_libraries(sram_record_table PRIVATE demvp_engine demvp_cli demvp_io)

# docs/architecture.md's register table is printed from the register map
# (modules/board_registers.hpp; tests/unit/test_register_map.cpp checks the committed one).
add_executable(gen_register_table tools/gen_register_table.cpp)
target_include_directories(gen_register_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gen_register_table PRIVATE demvp_cli)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/modules/CMakeLists.txt)
  add_subdirectory(modules)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/resources/CMakeLists.txt)
  add_subdirectory(resources)
endif()
