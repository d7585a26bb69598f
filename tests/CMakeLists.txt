include(GoogleTest)

# Pure code (parsers, datapath, physics, engines): one GoogleTest binary, no SystemC elaboration.
file(GLOB DEMVP_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(demvp_unit_tests ${DEMVP_UNIT_TESTS})
target_link_libraries(demvp_unit_tests PRIVATE demvp_software demvp_engine demvp_datapath
                      GTest::gtest_main)
target_compile_definitions(demvp_unit_tests PRIVATE
  DEMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DEMVP_BINARY_DIR="${PROJECT_BINARY_DIR}")
# test_json.cpp: platform/outputs/json.cpp, the reports' JSON, outside the libraries above.
target_sources(demvp_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/platform/outputs/json.cpp)
target_include_directories(demvp_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/platform)
target_link_libraries(demvp_unit_tests PRIVATE nlohmann_json::nlohmann_json)
gtest_discover_tests(demvp_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Bit-exactness of the datapath's fixed-point type against SystemC's sc_fixed (data types only).
file(GLOB DEMVP_FIXED_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixed/test_*.cpp)
if(DEMVP_FIXED_TESTS)
  add_executable(demvp_fixed_tests ${DEMVP_FIXED_TESTS})
  target_link_libraries(demvp_fixed_tests PRIVATE demvp_datapath SystemC::systemc GTest::gtest_main)
  target_compile_definitions(demvp_fixed_tests PRIVATE SC_INCLUDE_FX)
  gtest_discover_tests(demvp_fixed_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# SystemC tests: one executable (one elaboration) each, tests/sc/*.cpp.
file(GLOB DEMVP_SC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sc/test_*.cpp)
foreach(src ${DEMVP_SC_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(sc_${name} ${src})
  target_link_libraries(sc_${name} PRIVATE demvp_platform_lib)
  target_compile_definitions(sc_${name} PRIVATE DEMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME sc.${name} COMMAND sc_${name})
  set_tests_properties(sc.${name} PROPERTIES TIMEOUT 600)
endforeach()
# Variants of SystemC tests: the same executable with an argument, each its own process.
add_test(NAME sc.test_eq8_timing.swap-two-banks COMMAND sc_test_eq8_timing swap-two-banks)
add_test(NAME sc.test_eq8_timing.swap-one-bank COMMAND sc_test_eq8_timing swap-one-bank)
add_test(NAME sc.test_fsm_exclusive.dataflow COMMAND sc_test_fsm_exclusive dataflow)
add_test(NAME sc.test_register_debug.control_unit COMMAND sc_test_register_debug control_unit)
# The unit-time tests with the unit built one cycle (or one word) off the rule they check:
# each must fail (tests/sc/test_unit_times_*.cpp).
foreach(unit ccu cc_controller force movement interface control)
  if(TARGET sc_test_unit_times_${unit})
    add_test(NAME sc.test_unit_times_${unit}.one-cycle-more COMMAND sc_test_unit_times_${unit} one-cycle-more)
    set_tests_properties(sc.test_unit_times_${unit}.one-cycle-more PROPERTIES WILL_FAIL TRUE TIMEOUT 600)
  endif()
endforeach()

# Command-line and whole-platform tests: scripts driving the executables (tests/cli/*.sh).
file(GLOB DEMVP_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${DEMVP_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 900)
endforeach()
# Labels: `ctest -L referee` (the float reference against LAMMPS, docs/reference.md), `ctest -L slurm`
# (a sweep on a one-node Slurm cluster, docs/exploration.md; skipped, code 77, when not root).
if(TEST cli.test_lammps_reference)
  set_tests_properties(cli.test_lammps_reference PROPERTIES LABELS referee)
endif()
if(TEST cli.test_explore_slurm)
  set_tests_properties(cli.test_explore_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
