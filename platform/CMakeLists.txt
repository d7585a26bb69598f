# The platform above the SystemC models, in four rooms:
#   top/      elaboration (PlatformTop), faults, checkpoints, the report model
#   outputs/  every writer: JSON, VCD, timeline, state files, VTK, PNG, the debugger's CSV, progress
#   explore/  the architecture exploration (sweeps, studies, the section-5 reproduction)
#   apps/     the executables: parse, build, run, print
# The executables are built into this directory of the build tree (build/release/platform/).
# Every room includes the others' headers by room, e.g. "outputs/json.hpp".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
add_library(demvp_platform_lib top/top.cpp top/edge_exchange.cpp top/fault_injector.cpp top/readout.cpp top/sram_faults.cpp top/report.cpp top/checkpoint.cpp
            outputs/json.cpp outputs/vcd_tracer.cpp outputs/signal_tracer.cpp outputs/timeline_tracer.cpp
            outputs/state_dump.cpp outputs/vtk_output.cpp outputs/png_output.cpp outputs/debugger.cpp
            outputs/run_record.cpp)
target_include_directories(demvp_platform_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demvp_platform_lib PUBLIC demvp_sc_models demvp_engine demvp_software
                      SystemC::systemc SystemC::tlm nlohmann_json::nlohmann_json)
target_link_libraries(demvp_platform_lib PRIVATE PkgConfig::CAIRO)  # outputs/png_output.cpp

add_executable(dem_platform apps/dem_platform.cpp)
target_link_libraries(dem_platform PRIVATE demvp_platform_lib demvp_cli)

add_executable(dem_fit_host apps/dem_fit_host.cpp)
target_link_libraries(dem_fit_host PRIVATE demvp_software demvp_cli)

add_executable(dem_functional apps/dem_functional.cpp outputs/state_dump.cpp)
target_link_libraries(dem_functional PRIVATE demvp_engine demvp_software demvp_cli)

# The float reference alone, and the same run as a LAMMPS deck (docs/reference.md).
add_executable(dem_reference apps/dem_reference.cpp)
target_link_libraries(dem_reference PRIVATE demvp_software demvp_cli)

# Architecture exploration: sweeps, the CCU study, resource fit. No SystemC: it runs
# dem_platform as subprocesses.
add_executable(dem_explore apps/dem_explore.cpp explore/explore_sweep.cpp explore/explore_study.cpp outputs/json.cpp)
target_link_libraries(dem_explore PRIVATE demvp_resources demvp_software demvp_cli
                      nlohmann_json::nlohmann_json)
target_compile_definitions(dem_explore PRIVATE DEMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The section-5 reproduction (dem_explore --reproduce section5, docs/results.md).
target_sources(dem_explore PRIVATE explore/explore_reproduce.cpp)
# The word-length study (dem_explore --study wordlength, docs/results.md).
target_sources(dem_explore PRIVATE explore/explore_wordlength.cpp)
# The design search (dem_explore --study design, docs/results.md "The best design that fits").
target_sources(dem_explore PRIVATE explore/explore_design.cpp)
# The contact-slot study (dem_explore --study slots, docs/results.md).
target_sources(dem_explore PRIVATE explore/explore_slots.cpp)
