# Freestanding C++14, shared unchanged by the host build and the AVR firmware build
# (firmware/CMakeLists.txt adds this directory with the AVR toolchain).
file(GLOB BALLMOUSE_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(ballmouse_protocol STATIC ${BALLMOUSE_PROTOCOL_SOURCES})
target_include_directories(ballmouse_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
set_target_properties(ballmouse_protocol PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(ballmouse_protocol PRIVATE -fno-exceptions -fno-rtti)
if(BALLMOUSE_FUZZ)
  # Coverage feedback for the fuzz targets reaches into the decoders themselves.
  target_compile_options(ballmouse_protocol PRIVATE -fsanitize=fuzzer-no-link)
endif()
