# libFuzzer targets for the initialisation-file and --set parsers (docs/robustness.md).
# The main build uses g++; libFuzzer needs clang, so the targets are compiled here directly with
# clang++ -fsanitize=fuzzer,address,undefined from the few sources they need. Without a clang++
# that can link -fsanitize=fuzzer, the fuzz tests are registered but report SKIPPED (exit 77).
set(DEMVP_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs in the fuzz.* tests")
find_program(DEMVP_FUZZ_CXX NAMES clang++ clang++-16 clang++-15 clang++-14
             DOC "clang++ with libFuzzer (-fsanitize=fuzzer) for tests/fuzz")

set(DEMVP_FUZZ_OK FALSE)
set(DEMVP_FUZZ_WHY "no clang++ found (install the Debian packages clang and libclang-rt-14-dev)")
if(DEMVP_FUZZ_CXX)
  # Probe once per configure: compile and link an empty fuzz target.
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(
    COMMAND ${DEMVP_FUZZ_CXX} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp
            -o ${probe_dir}/probe
    RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_VARIABLE probe_err)
  if(probe_rc EQUAL 0)
    set(DEMVP_FUZZ_OK TRUE)
  else()
    string(CONCAT DEMVP_FUZZ_WHY "${DEMVP_FUZZ_CXX} cannot link -fsanitize=fuzzer,address,"
           "undefined (install the Debian package libclang-rt-14-dev)")
  endif()
endif()

set(fuzz_sources
  ${PROJECT_SOURCE_DIR}/software/config/config.cpp
  ${PROJECT_SOURCE_DIR}/software/config/record_layout.cpp
  ${PROJECT_SOURCE_DIR}/software/common/physics.cpp
  ${PROJECT_SOURCE_DIR}/software/scenario/scenario.cpp
  ${PROJECT_SOURCE_DIR}/software/io/numbers.cpp)
set(fuzz_headers
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_checks.hpp
  ${PROJECT_SOURCE_DIR}/software/config/config.hpp
  ${PROJECT_SOURCE_DIR}/software/common/physics.hpp
  ${PROJECT_SOURCE_DIR}/software/scenario/scenario.hpp
  ${PROJECT_SOURCE_DIR}/software/io/numbers.hpp)

foreach(target config override)
  if(DEMVP_FUZZ_OK)
    set(exe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${target})
    add_custom_command(
      OUTPUT ${exe}
      COMMAND ${DEMVP_FUZZ_CXX} -std=c++17 -O1 -g -Wall -Wextra -fno-omit-frame-pointer
              -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
              -I${PROJECT_SOURCE_DIR}/software -I${CMAKE_CURRENT_SOURCE_DIR}
              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp ${fuzz_sources} -o ${exe}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp ${fuzz_sources} ${fuzz_headers}
      COMMENT "Building libFuzzer target fuzz_${target} with ${DEMVP_FUZZ_CXX}"
      VERBATIM)
    add_custom_target(demvp_fuzz_${target} ALL DEPENDS ${exe})
    add_test(NAME fuzz.${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${exe}
                     ${CMAKE_CURRENT_SOURCE_DIR} ${target} ${DEMVP_FUZZ_SECONDS})
    # libFuzzer's own budget is DEMVP_FUZZ_SECONDS; the margin covers start-up and replays.
    math(EXPR fuzz_timeout "${DEMVP_FUZZ_SECONDS} + 240")
    set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT ${fuzz_timeout})
  else()
    add_test(NAME fuzz.${target}
             COMMAND bash -c "echo 'SKIPPED: fuzz.${target}: $1'; exit 77" _ "${DEMVP_FUZZ_WHY}")
    set_tests_properties(fuzz.${target} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
if(NOT DEMVP_FUZZ_OK)
  message(STATUS "demvp: fuzz tests will be SKIPPED: ${DEMVP_FUZZ_WHY}")
endif()
