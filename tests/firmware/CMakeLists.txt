# Firmware-in-the-loop tests (docs/testing.md §5): the real bridge ELF on simavr's ATmega32U4, the
# project's emulated serial devices on USART1 and a simulated USB host; the latency benchmark;
# and the test-only hidapi backed by the same simulation.
if(NOT BALLMOUSE_FIRMWARE)
  return()
endif()

find_package(PkgConfig REQUIRED)
# simavr.pc lists libelf as a private requirement: libelf-dev must be installed (setup.sh).
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)

# Built by the top-level `firmware` external project (cmake/Firmware.cmake).
set(BALLMOUSE_BRIDGE_ELF ${CMAKE_BINARY_DIR}/firmware/ballmouse-bridge.elf)

file(GLOB harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(ballmouse_firmware_harness STATIC ${harness_sources})
target_include_directories(ballmouse_firmware_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_firmware_harness
  PUBLIC PkgConfig::SIMAVR ballmouse_emulator ballmouse_protocol)
target_compile_definitions(ballmouse_firmware_harness
  PRIVATE BALLMOUSE_BRIDGE_ELF="${BALLMOUSE_BRIDGE_ELF}")
# Whatever links the harness needs the ELF built first.
add_dependencies(ballmouse_firmware_harness firmware)

add_subdirectory(sim_hidapi)

# One program per <name>_test.cpp, each case registered as "firmware.<Suite>.<Case>". They share
# a main that adds the suite's own "N passed, N failed" line to gtest's summary.
add_library(ballmouse_firmware_test_main OBJECT test_main.cpp)
target_link_libraries(ballmouse_firmware_test_main PRIVATE GTest::gtest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS test_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:ballmouse_firmware_test_main>)
  target_link_libraries(${name} PRIVATE ballmouse_firmware_harness GTest::gtest)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # REQUIRED_FILES: without the ELF a case is reported as not run, not as passed.
  gtest_discover_tests(${name} TEST_PREFIX "firmware." DISCOVERY_TIMEOUT 30
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS firmware TIMEOUT 300
                                  REQUIRED_FILES ${BALLMOUSE_BRIDGE_ELF})
endforeach()
target_link_libraries(sim_hidapi_test PRIVATE ballmouse_sim_hidapi)
# Every board's build (firmware/CMakeLists.txt), for what differs between boards.
target_compile_definitions(bootloader_test
  PRIVATE BALLMOUSE_BOARD_ELF_DIR="${CMAKE_BINARY_DIR}/firmware/boards")

# The latency benchmark: built on demand with the other benchmarks (`--target bench`).
add_executable(bridge_latency_bench EXCLUDE_FROM_ALL latency_bench.cpp)
target_link_libraries(bridge_latency_bench PRIVATE ballmouse_firmware_harness)
set_target_properties(bridge_latency_bench
  PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# bench/ is configured after tests/, so the dependency is added once the top level is done.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}
               CALL add_dependencies bench bridge_latency_bench)
