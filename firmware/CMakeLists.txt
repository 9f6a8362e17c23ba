# The AVR side, built with cmake/avr-toolchain.cmake (see cmake/Firmware.cmake): protocol/ for the
# ATmega32U4 with its size report, and the bridge firmware ballmouse-bridge.elf / .hex, whose
# flash and static RAM are printed and checked against the limits below.
cmake_minimum_required(VERSION 3.25)
project(ballmouse_firmware LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Werror -mrelax)
add_link_options(-mrelax)
# Link-time optimisation across the firmware and protocol/: it inlines the small calls of the
# per-packet path (docs/bridge.md §5 allows 100 us from a packet's end to its report) and takes
# about 2 KiB less flash than separate objects.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)

set(BALLMOUSE_BOARD pro_micro CACHE STRING "Board the firmware is built for")
set_property(CACHE BALLMOUSE_BOARD PROPERTY STRINGS pro_micro leonardo teensy2 dfu)
if(NOT BALLMOUSE_BOARD MATCHES "^(pro_micro|leonardo|teensy2|dfu)$")
  message(FATAL_ERROR "BALLMOUSE_BOARD must be pro_micro, leonardo, teensy2 or dfu")
endif()

# 28 KiB leaves the top 4 KiB of the 32 KiB flash to a bootloader (Caterina); the 2.5 KiB of RAM
# keep 512 bytes for the stack.
set(BALLMOUSE_FLASH_LIMIT 28672)
set(BALLMOUSE_RAM_LIMIT 2048)

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../protocol ${CMAKE_BINARY_DIR}/protocol)
# The size report reads the archive's machine code, so the objects keep it beside the LTO code.
target_compile_options(ballmouse_protocol PRIVATE -ffat-lto-objects)

# Per-object and total flash (text + data) and static RAM (data + bss) of protocol/.
add_custom_target(protocol_size ALL
  COMMAND ${CMAKE_SIZE} --totals $<TARGET_FILE:ballmouse_protocol>
  COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE} -DARCHIVE=$<TARGET_FILE:ballmouse_protocol>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/print_size.cmake
  DEPENDS ballmouse_protocol
  VERBATIM)

file(GLOB BALLMOUSE_FIRMWARE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/drivers/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/usb/*.cpp)

# One bridge firmware for `board`, written as <target>.elf and .hex in `directory`, its size
# checked against the limits.
function(add_bridge_firmware target board directory)
  add_executable(${target} ${BALLMOUSE_FIRMWARE_SOURCES})
  string(TOUPPER ${board} board_macro)
  target_compile_definitions(${target} PRIVATE BALLMOUSE_BOARD_${board_macro})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${target} PRIVATE -Wshadow -Wconversion -Wno-sign-conversion)
  target_link_libraries(${target} PRIVATE ballmouse_protocol)
  set_target_properties(${target} PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${directory})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:${target}> ${directory}/${target}.hex
    COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE} -DELF=$<TARGET_FILE:${target}>
            -DFLASH_LIMIT=${BALLMOUSE_FLASH_LIMIT} -DRAM_LIMIT=${BALLMOUSE_RAM_LIMIT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake
    BYPRODUCTS ${directory}/${target}.hex
    VERBATIM)
endfunction()

# Tools and documents rely on build/firmware/ballmouse-bridge.elf and .hex.
add_bridge_firmware(ballmouse-bridge ${BALLMOUSE_BOARD} ${CMAKE_BINARY_DIR})
# Every board's build, for the tests of what differs between boards (the bootloader entry).
foreach(board IN ITEMS pro_micro leonardo teensy2 dfu)
  add_bridge_firmware(ballmouse-bridge-${board} ${board} ${CMAKE_BINARY_DIR}/boards)
endforeach()
