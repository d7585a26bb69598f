# SystemC/TLM-2.0 models of the hardware blocks, one header/source pair per block (PCI bus,
# host memory, board bridge, SRAM bank, DMA engine, FPGA units). New blocks dropped next to these
# files are picked up by the glob without editing this file.
file(GLOB DEMVP_SC_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(demvp_sc_models STATIC ${DEMVP_SC_MODEL_SOURCES})
target_include_directories(demvp_sc_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(demvp_sc_models PUBLIC SystemC::systemc SystemC::tlm
                      demvp_engine demvp_datapath demvp_software)

add_library(demvp_platform_stub INTERFACE)
