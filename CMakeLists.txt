cmake_minimum_required(VERSION 3.25)
project(demvp VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)  # Debian's libsystemc 2.3.4 is built as C++17
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DEMVP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_compile_options(-Wall -Wextra)
if(DEMVP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# SystemC and TLM-2.0 through pkg-config: Debian ships no CMake config for them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET GLOBAL systemc>=2.3)
pkg_check_modules(TLM REQUIRED IMPORTED_TARGET GLOBAL tlm)
add_library(SystemC::systemc ALIAS PkgConfig::SYSTEMC)
add_library(SystemC::tlm ALIAS PkgConfig::TLM)
# The PNG images (platform/outputs/png_output.cpp): drawn and written by cairo.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(GTest)  # the tests' only: `make test` installs it (scripts/setup.sh test)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the reports and sweep files (platform/outputs/json.hpp)

enable_testing()

add_subdirectory(software)
add_subdirectory(sc_models)
add_subdirectory(platform)
# The tests and the RTL need the test tier's packages (GoogleTest, Verilator, Yosys; clang for the
# fuzzers): configured when they are there, and `make test` configures again once it has
# installed them.
if(GTest_FOUND)
  add_subdirectory(rtl)
  add_subdirectory(tests)
  set(DEMVP_TESTS ON CACHE INTERNAL "the tests are configured")
else()
  message(STATUS "GoogleTest not found: the tests and the RTL are not configured (make test installs the test tier)")
  set(DEMVP_TESTS OFF CACHE INTERNAL "the tests are configured")
endif()
add_subdirectory(bench)
