# Builds the AVR side (firmware/) with its own toolchain into build/firmware, as part of `all`.
include(ExternalProject)

find_program(AVR_GXX avr-g++)
if(NOT AVR_GXX)
  message(FATAL_ERROR "avr-g++ not found: run scripts/setup.sh (Debian gcc-avr, avr-libc), "
                      "or configure with -DBALLMOUSE_FIRMWARE=OFF")
endif()

set(BALLMOUSE_BOARD pro_micro CACHE STRING "Board the bridge firmware is built for: pro_micro, leonardo, teensy2 or dfu")

ExternalProject_Add(firmware
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware
  BINARY_DIR ${CMAKE_BINARY_DIR}/firmware
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-toolchain.cmake
             -DCMAKE_BUILD_TYPE=MinSizeRel
             -DBALLMOUSE_BOARD=${BALLMOUSE_BOARD}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)
