# Tests against real peers: spacenavd on the emulator's pty, and the ballmouse tool itself.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME tools.decode_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/decode_cli_test.py
                 $<TARGET_FILE:ballmouse>)
set_tests_properties(tools.decode_cli PROPERTIES LABELS tools)

# Saves that cannot finish: a full disk and a read-only folder (tmpfs in a private mount
# namespace), and SIGKILL at spread moments of a save.
add_test(NAME tools.save_faults
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/save_faults_test.py
                 --ballmouse $<TARGET_FILE:ballmouse>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/save-faults)
set_tests_properties(tools.save_faults PROPERTIES LABELS tools TIMEOUT 120)

# Exit statuses, messages, --version and JSON lines of both programs, from the user's side.
set(sculpt_program)
if(TARGET ballmouse-sculpt)
  set(sculpt_program --sculpt $<TARGET_FILE:ballmouse-sculpt>)
endif()
add_test(NAME tools.cli_conventions
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions_test.py
                 --ballmouse $<TARGET_FILE:ballmouse> ${sculpt_program})
set_tests_properties(tools.cli_conventions PROPERTIES LABELS tools TIMEOUT 120)

# `ballmouse monitor --serial` and `record --serial` against `ballmouse emulate` for every model,
# as a user runs them: it needs no daemon and nothing preloaded, so it is always registered.
add_test(NAME system.serial_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serial_cli_test.py
                 --ballmouse $<TARGET_FILE:ballmouse>)
set_tests_properties(system.serial_cli PROPERTIES LABELS system TIMEOUT 90)

# `ballmouse bridge flash` writing the firmware's .hex with the real avrdude into a test-only
# AVR109 bootloader on a pty (avr109_responder.py).
if(BALLMOUSE_FIRMWARE)
  add_test(NAME system.flash_cli
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/flash_cli_test.py
                   --ballmouse $<TARGET_FILE:ballmouse>
                   --hex ${CMAKE_BINARY_DIR}/firmware/ballmouse-bridge.hex)
  set_tests_properties(system.flash_cli PROPERTIES LABELS system TIMEOUT 180)
endif()

if(NOT BALLMOUSE_SYSTEM_TESTS)
  return()
endif()

find_library(SPNAV_LIBRARY spnav REQUIRED)
find_path(SPNAV_INCLUDE_DIR spnav.h REQUIRED)
add_executable(spnav_client spnav_client.cpp)
target_include_directories(spnav_client PRIVATE ${SPNAV_INCLUDE_DIR})
# libspnav 1.0 uses sqrt and sincos without linking libm (docs/architecture.md §5.5).
target_link_libraries(spnav_client PRIVATE ${SPNAV_LIBRARY} m)
set_target_properties(spnav_client PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_test(NAME system.spacenavd_differential
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/spacenavd_differential.py
                 --ballmouse $<TARGET_FILE:ballmouse> --client $<TARGET_FILE:spnav_client>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/spacenavd)
set_tests_properties(system.spacenavd_differential PROPERTIES LABELS system TIMEOUT 120)

if(BALLMOUSE_FIRMWARE)
  add_subdirectory(linux-usb)
endif()
