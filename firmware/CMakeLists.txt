# The AVR side, built with cmake/avr-toolchain.cmake (see cmake/Firmware.cmake).
# It compiles every protocol/ source for the ATmega32U4 and reports the flash and RAM it takes.
cmake_minimum_required(VERSION 3.25)
project(ballmouse_firmware LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Werror)

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../protocol ${CMAKE_BINARY_DIR}/protocol)

# Per-object and total flash (text + data) and static RAM (data + bss) of protocol/.
add_custom_target(protocol_size ALL
  COMMAND ${CMAKE_SIZE} --totals $<TARGET_FILE:ballmouse_protocol>
  COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE} -DARCHIVE=$<TARGET_FILE:ballmouse_protocol>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/print_size.cmake
  DEPENDS ballmouse_protocol
  VERBATIM)
