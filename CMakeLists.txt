cmake_minimum_required(VERSION 3.25)
project(ballmouse VERSION 0.1.0 LANGUAGES C CXX)

# The one build: the freestanding protocol library, the host programs and their tests.
# The bridge firmware is a separate CMake project built with the AVR toolchain file
# (firmware/CMakeLists.txt), driven from here as an external project into build/firmware.

option(BALLMOUSE_WERROR "Treat compiler warnings as errors" OFF)
option(BALLMOUSE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BALLMOUSE_TSAN "Build with ThreadSanitizer (the tsan preset: the threads' tests)" OFF)
option(BALLMOUSE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(BALLMOUSE_FIRMWARE "Build the AVR side (needs gcc-avr and avr-libc)" ON)
option(BALLMOUSE_SCULPT "Build the sculpt core and ballmouse-sculpt (needs OpenMesh and GLM)" ON)
option(BALLMOUSE_GUI "Build the sculptor's window (needs GLFW, epoxy, Dear ImGui, stb)" ON)
option(BALLMOUSE_SYSTEM_TESTS "Register tests that start real peers (spacenavd)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(BALLMOUSE_WERROR)
  add_compile_options(-Werror)
endif()
if(BALLMOUSE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BALLMOUSE_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Coverage for the fuzzers in every library they link (tests/fuzz).
if(BALLMOUSE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Programs land directly in build/ (tools, docs and checks rely on build/ballmouse).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

include(CTest)

add_subdirectory(protocol)
add_subdirectory(host)
include(cmake/Install.cmake)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

if(BALLMOUSE_FIRMWARE)
  include(cmake/Firmware.cmake)
endif()
