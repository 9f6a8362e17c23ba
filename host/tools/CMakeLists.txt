file(GLOB BALLMOUSE_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ballmouse ${BALLMOUSE_TOOL_SOURCES})
target_link_libraries(ballmouse PRIVATE ballmouse_emulator ballmouse_protocol
                      nlohmann_json::nlohmann_json CLI11::CLI11)
if(TARGET ballmouse_input)
  target_link_libraries(ballmouse PRIVATE ballmouse_input PkgConfig::HIDAPI)
endif()
