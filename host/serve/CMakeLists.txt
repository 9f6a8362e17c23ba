# `ballmouse serve`: the bridge's HID device through Linux uhid, fed by the host's serial session.
file(GLOB BALLMOUSE_SERVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ballmouse_serve STATIC ${BALLMOUSE_SERVE_SOURCES})
target_include_directories(ballmouse_serve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_serve PUBLIC ballmouse_input ballmouse_protocol ballmouse_common)
