# Input sources (one file per backend) behind host/input/source.h, the shared input mapping, and
# the device options (--hid, --serial, ...) of every program that reads a device.
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET GLOBAL hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
find_library(SPNAV_LIBRARY spnav REQUIRED)
find_path(SPNAV_INCLUDE_DIR spnav.h REQUIRED)

file(GLOB BALLMOUSE_INPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ballmouse_input STATIC ${BALLMOUSE_INPUT_SOURCES})
target_include_directories(ballmouse_input PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${SPNAV_INCLUDE_DIR})
# hidapi is linked by the programs, not here, so tests can put the simulated bridge's
# test-only hidapi in its place (tests/firmware).
target_include_directories(ballmouse_input PUBLIC ${HIDAPI_INCLUDE_DIRS})
# libspnav 1.0 uses sqrt and sincos without linking libm (docs/architecture.md §5.5).
target_link_libraries(ballmouse_input
  PUBLIC ballmouse_protocol ballmouse_common nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE PkgConfig::LIBUSB PkgConfig::LIBSERIALPORT ${SPNAV_LIBRARY} m)
