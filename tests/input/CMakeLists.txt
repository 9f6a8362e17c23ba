# One test program per tests/input/<name>_test.cpp, registered case by case with CTest as
# "input.<Suite>.<Case>". hidapi is not linked: the sources are tested through their seams, and a
# test that needs the hidapi API links the simulated bridge's test-only hidapi itself.

# libserialport on a pseudo-terminal needs the modem-line ioctls emulated
# (docs/architecture.md §5.3).
# SerialPort opens a pty through termios without them; only the test of its libserialport path
# runs with this shim preloaded. No test of a user-facing command preloads anything.
add_library(pty_ioctl_shim SHARED pty_ioctl_shim.cpp)
target_link_libraries(pty_ioctl_shim PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pty_ioctl_shim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(pty_preload $<TARGET_FILE:pty_ioctl_shim>)
if(BALLMOUSE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # g++ links the ASan runtime dynamically, and ASan insists on coming first among the preloaded
  # libraries.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(pty_preload ${asan_runtime}:${pty_preload})
endif()
set(pty_tests serial_port_libserialport_test)
# The tests whose sources run threads that share state with the caller's: the tsan preset runs
# these under ThreadSanitizer.
set(thread_tests device_thread_test serial_source_test replay_source_test hid_source_test)

# These run against the real bridge firmware through the test-only hidapi. Without the firmware
# each is still registered, as a test that fails and says why.
set(firmware_tests hid_source_bridge_test)

file(GLOB input_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS input_test_sources)
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST firmware_tests AND NOT TARGET ballmouse_sim_hidapi)
    add_test(NAME input.${name}
             COMMAND sh -c "echo '${name} needs the bridge firmware and simavr: configure with \
BALLMOUSE_FIRMWARE=ON (scripts/setup.sh installs gcc-avr)' >&2; exit 1")
    set_tests_properties(input.${name} PROPERTIES LABELS input)
    continue()
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ballmouse_input ballmouse_emulator ballmouse_protocol
                        GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # gtest_discover_tests flattens a list of labels, so a test has one: in the tsan build the
  # threads' tests are the label threads, which its test preset runs.
  if(BALLMOUSE_TSAN AND name IN_LIST thread_tests)
    set(test_properties LABELS threads)
  else()
    set(test_properties LABELS input)
  endif()
  if(name IN_LIST pty_tests)
    add_dependencies(${name} pty_ioctl_shim)
    list(APPEND test_properties ENVIRONMENT LD_PRELOAD=${pty_preload})
  endif()
  # The sculptor's device thread over the input sources: its one source file, without the GUI.
  if(name STREQUAL "device_thread_test")
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/host/app/device_thread.cpp)
  endif()
  # The test-only hidapi, in place of libhidapi.
  if(name IN_LIST firmware_tests)
    target_link_libraries(${name} PRIVATE ballmouse_sim_hidapi)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "input." DISCOVERY_TIMEOUT 30
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ${test_properties})
endforeach()

# `ballmouse hid-decode` end to end: the test runs the built tool.
if(TARGET hid_decode_cli_test)
  target_compile_definitions(hid_decode_cli_test PRIVATE
                             BALLMOUSE_TOOL_PATH="$<TARGET_FILE:ballmouse>")
  add_dependencies(hid_decode_cli_test ballmouse)
endif()

# `ballmouse monitor` and `record` end to end: a replay, the mapping file, and an emulated ball
# read over a pty through the serial source.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME input.monitor_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/monitor_cli_test.py
                 --ballmouse $<TARGET_FILE:ballmouse>)
set_tests_properties(input.monitor_cli PROPERTIES LABELS input TIMEOUT 120)

# A pty flooded with garbage at full speed for 10 s under `ballmouse monitor --serial`: it keeps
# up and its memory stays flat (the issue's minute: serial_flood_test.py --seconds 60).
add_test(NAME input.serial_flood
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serial_flood_test.py
                 --ballmouse $<TARGET_FILE:ballmouse> --seconds 10)
set_tests_properties(input.serial_flood PROPERTIES LABELS input TIMEOUT 60)

# The spacenavd client source against a real spacenavd reading the emulator: it starts a daemon,
# so it is a system test, run in a private mount namespace (run_in_private_run.sh).
if(BALLMOUSE_SYSTEM_TESTS)
  add_executable(spacenav_source_peer spacenav_source_peer.cpp)
  target_include_directories(spacenav_source_peer PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(spacenav_source_peer PRIVATE ballmouse_input ballmouse_emulator
                        ballmouse_protocol GTest::gtest GTest::gtest_main)
  set_target_properties(spacenav_source_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                        ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME system.spacenav_source
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_in_private_run.sh
                   $<TARGET_FILE:spacenav_source_peer>)
  set_tests_properties(system.spacenav_source PROPERTIES LABELS system TIMEOUT 90)
endif()
