# Benchmarks: run by scripts/bench.sh (make bench), never by ctest.
file(GLOB DEMVP_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${DEMVP_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE demvp_engine demvp_software)
endforeach()
