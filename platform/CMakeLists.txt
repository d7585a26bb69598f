# Board and system assembly, and the executables.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/top.cpp)
  add_library(demvp_platform_lib top.cpp)
  target_include_directories(demvp_platform_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(demvp_platform_lib PUBLIC demvp_sc_models demvp_engine demvp_software
                        SystemC::systemc SystemC::tlm Boost::program_options)
endif()
add_executable(dem_platform dem_platform.cpp)
target_link_libraries(dem_platform PRIVATE demvp_engine demvp_software Boost::program_options)
