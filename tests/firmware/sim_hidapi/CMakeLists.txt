# The test-only hidapi (hidsim.h): hidapi 0.13's API on the simulated bridge, linked in place of
# libhidapi-hidraw by tests that run host HID code against the real firmware. Only hidapi's
# header is used, never its library.
pkg_check_modules(SIM_HIDAPI_HEADERS REQUIRED hidapi-hidraw)

add_library(ballmouse_sim_hidapi STATIC sim_hidapi.cpp simulation.cpp usage_pairs.cpp)
# Both spellings of the include work: <hidapi/hidapi.h> and <hidapi.h>.
target_include_directories(ballmouse_sim_hidapi PUBLIC ${SIM_HIDAPI_HEADERS_INCLUDE_DIRS})
target_link_libraries(ballmouse_sim_hidapi PUBLIC ballmouse_firmware_harness)
