# The RTL of the three datapath units (rtl/*.v) and its equivalence harnesses: each unit is
# Verilated (Verilator, C++ output) at build time with the parameters of a configuration
# (rtl_params: formats and KCM constants from hw::make_constants), and a harness drives the
# Verilated unit and the model's functions (sc_models/datapath/units.hpp) with the same
# operands (ctest -R rtl). `make synth` (ctest -L synth) runs Yosys on each unit (rtl/synth.sh).
find_program(DEMVP_VERILATOR verilator REQUIRED)
find_program(DEMVP_YOSYS yosys REQUIRED)
execute_process(COMMAND ${DEMVP_VERILATOR} --getenv VERILATOR_ROOT
                OUTPUT_VARIABLE DEMVP_VERILATOR_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE)
set(DEMVP_VERILATOR_INC ${DEMVP_VERILATOR_ROOT}/include)

# Verilator's run-time library, compiled once (third-party code: its warnings are not ours).
add_library(demvp_verilated STATIC ${DEMVP_VERILATOR_INC}/verilated.cpp
                                   ${DEMVP_VERILATOR_INC}/verilated_threads.cpp)
target_include_directories(demvp_verilated SYSTEM PUBLIC ${DEMVP_VERILATOR_INC} ${DEMVP_VERILATOR_INC}/vltstd)
target_compile_options(demvp_verilated PRIVATE -w)
target_link_libraries(demvp_verilated PUBLIC Threads::Threads)

add_executable(rtl_params harness/rtl_params.cpp)
target_link_libraries(rtl_params PRIVATE demvp_software demvp_datapath)

set(DEMVP_RTL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(DEMVP_RTL_CONFIG ${PROJECT_SOURCE_DIR}/tests/configs/dense.ini)
file(GLOB DEMVP_RTL_SOURCES CONFIGURE_DEPENDS ${DEMVP_RTL_DIR}/*.v)
set(DEMVP_VERILATOR_MAKEFLAGS "CXX=${CMAKE_CXX_COMPILER}")
find_program(DEMVP_CCACHE ccache)
if(DEMVP_CCACHE)
  list(APPEND DEMVP_VERILATOR_MAKEFLAGS "OBJCACHE=${DEMVP_CCACHE}")
endif()
string(JOIN " " DEMVP_VERILATOR_MAKEFLAGS ${DEMVP_VERILATOR_MAKEFLAGS})

# demvp_rtl_unit(TOP UNIT CONFIG VARIANT): Verilates rtl/TOP.v with UNIT's parameters (ccu, fu,
# mu) at CONFIG into the library V<TOP> of obj_TOP_VARIANT and builds the harness
# rtl/harness/test_TOP.cpp as rtl_test_TOP_VARIANT, test rtl.TOP.VARIANT.
function(demvp_rtl_unit top unit config variant)
  set(params ${CMAKE_CURRENT_BINARY_DIR}/${top}_${variant}.vc)
  add_custom_command(OUTPUT ${params}
    COMMAND rtl_params --config ${config} --unit ${unit} --out ${params}
    DEPENDS rtl_params ${config}
    COMMENT "RTL parameters of ${top} (${variant})")
  set(mdir ${CMAKE_CURRENT_BINARY_DIR}/obj_${top}_${variant})
  add_custom_command(OUTPUT ${mdir}/V${top}__ALL.a ${mdir}/V${top}.h
    COMMAND ${DEMVP_RTL_DIR}/verilate.sh ${DEMVP_VERILATOR} ${mdir} ${top} ${params}
            "${DEMVP_VERILATOR_MAKEFLAGS}" ${DEMVP_RTL_DIR}/${top}.v
    DEPENDS ${DEMVP_RTL_SOURCES} ${params} ${DEMVP_RTL_DIR}/verilate.sh
    COMMENT "Verilating ${top}"
    VERBATIM)
  set(exe rtl_test_${top}_${variant})
  add_custom_target(verilate_${top}_${variant} DEPENDS ${mdir}/V${top}__ALL.a)
  add_executable(${exe} harness/test_${top}.cpp)
  target_include_directories(${exe} PRIVATE ${mdir} ${DEMVP_RTL_DIR}/harness)
  target_link_libraries(${exe} PRIVATE ${mdir}/V${top}__ALL.a demvp_verilated demvp_software
                        demvp_datapath)
  add_dependencies(${exe} verilate_${top}_${variant})
  add_test(NAME rtl.${top}.${variant} COMMAND ${exe} ${config})
  set_tests_properties(rtl.${top}.${variant} PROPERTIES LABELS rtl TIMEOUT 300)
endfunction()

# dense: the constants of tests/configs/dense.ini (the platform test's); stress: those of
# tests/configs/rtl_stress.ini, where the saturating paths dense.ini cannot reach saturate.
set(DEMVP_RTL_STRESS ${PROJECT_SOURCE_DIR}/tests/configs/rtl_stress.ini)
demvp_rtl_unit(contact_check_unit ccu ${DEMVP_RTL_CONFIG} dense)
demvp_rtl_unit(movement_update_unit mu ${DEMVP_RTL_CONFIG} dense)
demvp_rtl_unit(movement_update_unit mu ${DEMVP_RTL_STRESS} stress)
demvp_rtl_unit(force_update_unit fu ${DEMVP_RTL_CONFIG} dense)
demvp_rtl_unit(force_update_unit fu ${DEMVP_RTL_STRESS} stress)
# word20: tests/configs/rtl_word20.ini, dense.ini's constants at a 20-bit word (the RTL's W, PF and
# VF are parameters; the model's formats come from fpga.word_bits).
set(DEMVP_RTL_WORD20 ${PROJECT_SOURCE_DIR}/tests/configs/rtl_word20.ini)
demvp_rtl_unit(contact_check_unit ccu ${DEMVP_RTL_WORD20} word20)
demvp_rtl_unit(movement_update_unit mu ${DEMVP_RTL_WORD20} word20)
demvp_rtl_unit(force_update_unit fu ${DEMVP_RTL_WORD20} word20)

# Synthesis (rtl/synth.sh): Yosys for the Virtex-E on each unit, and synth_report's table.
add_executable(synth_report harness/synth_report.cpp)
target_link_libraries(synth_report PRIVATE nlohmann_json::nlohmann_json demvp_resources)
add_test(NAME rtl.synth COMMAND ${DEMVP_RTL_DIR}/synth.sh ${PROJECT_BINARY_DIR}
                                ${PROJECT_SOURCE_DIR}/configs/benchmark.ini ${CMAKE_CURRENT_BINARY_DIR}/synth_test)
set_tests_properties(rtl.synth PROPERTIES LABELS synth TIMEOUT 900)

# The platform through the RTL (docs/rtl.md, "The platform through the RTL"): the engine's sources
# compiled again with DEMVP_DATAPATH_RTL (sc_models/datapath/units.hpp then hands the force and
# movement updates to rtl/harness/rtl_datapath.cpp, which clocks the dense Verilated units), and
# dem_platform_rtl: the platform with that engine (test rtl.platform_rtl, rtl/test_platform_rtl.sh).
foreach(unit fu mu)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/params_${unit}.hpp
    COMMAND rtl_params --config ${DEMVP_RTL_CONFIG} --unit ${unit} --header
            --out ${CMAKE_CURRENT_BINARY_DIR}/params_${unit}.hpp
    DEPENDS rtl_params ${DEMVP_RTL_CONFIG}
    COMMENT "RTL parameters of the ${unit} unit as a header")
endforeach()
add_library(demvp_rtl_datapath STATIC harness/rtl_datapath.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/params_fu.hpp ${CMAKE_CURRENT_BINARY_DIR}/params_mu.hpp)
target_include_directories(demvp_rtl_datapath PRIVATE ${CMAKE_CURRENT_BINARY_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/obj_force_update_unit_dense
  ${CMAKE_CURRENT_BINARY_DIR}/obj_movement_update_unit_dense ${DEMVP_RTL_DIR}/harness)
target_link_libraries(demvp_rtl_datapath PUBLIC
  ${CMAKE_CURRENT_BINARY_DIR}/obj_force_update_unit_dense/Vforce_update_unit__ALL.a
  ${CMAKE_CURRENT_BINARY_DIR}/obj_movement_update_unit_dense/Vmovement_update_unit__ALL.a
  demvp_verilated demvp_software demvp_datapath)
add_dependencies(demvp_rtl_datapath verilate_force_update_unit_dense verilate_movement_update_unit_dense)

get_target_property(DEMVP_ENGINE_SOURCES demvp_engine SOURCES)
get_target_property(DEMVP_ENGINE_DIR demvp_engine SOURCE_DIR)
list(TRANSFORM DEMVP_ENGINE_SOURCES PREPEND ${DEMVP_ENGINE_DIR}/)
add_library(demvp_engine_rtl STATIC ${DEMVP_ENGINE_SOURCES})
target_compile_definitions(demvp_engine_rtl PUBLIC DEMVP_DATAPATH_RTL)
target_include_directories(demvp_engine_rtl PUBLIC ${DEMVP_ENGINE_DIR})
target_link_libraries(demvp_engine_rtl PUBLIC demvp_datapath demvp_software Threads::Threads demvp_rtl_datapath)

# The platform's own objects with the engine's RTL variant linked whole and first: the linker then
# takes every engine symbol from it and none from demvp_engine.
# rtl/harness/dem_platform_rtl.cpp's main checks the configuration's constants before the run and
# calls dem_platform's (compiled as dem_platform_main).
add_executable(dem_platform_rtl harness/dem_platform_rtl.cpp ${PROJECT_SOURCE_DIR}/platform/apps/dem_platform.cpp)
set_source_files_properties(${PROJECT_SOURCE_DIR}/platform/apps/dem_platform.cpp  # in rtl/'s scope only
                            PROPERTIES COMPILE_DEFINITIONS main=dem_platform_main)
target_link_libraries(dem_platform_rtl PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,demvp_engine_rtl>"
                      demvp_platform_lib demvp_cli)
add_test(NAME rtl.platform_rtl COMMAND bash ${DEMVP_RTL_DIR}/test_platform_rtl.sh ${PROJECT_BINARY_DIR}
                                       ${PROJECT_SOURCE_DIR})
set_tests_properties(rtl.platform_rtl PROPERTIES LABELS rtl TIMEOUT 600)
