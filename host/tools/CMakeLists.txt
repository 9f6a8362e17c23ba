# The device options are shared with ballmouse-sculpt.
add_library(ballmouse_source_options STATIC ${CMAKE_CURRENT_SOURCE_DIR}/source_options.cpp)
target_include_directories(ballmouse_source_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_source_options PUBLIC CLI11::CLI11)

file(GLOB BALLMOUSE_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLMOUSE_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/source_options.cpp)
add_executable(ballmouse ${BALLMOUSE_TOOL_SOURCES})
target_link_libraries(ballmouse PRIVATE ballmouse_emulator ballmouse_protocol
                      ballmouse_source_options nlohmann_json::nlohmann_json CLI11::CLI11)
if(TARGET ballmouse_input)
  target_link_libraries(ballmouse PRIVATE ballmouse_input PkgConfig::HIDAPI)
endif()
