# The command line both programs share (exit statuses, --version) is a library that
# ballmouse-sculpt links too; the device options are host/input's.
set(version_source ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
add_custom_target(ballmouse_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${version_source} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_source}
  COMMENT "Version: ${PROJECT_VERSION} and the git description")
set(BALLMOUSE_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/command_line.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/version.cpp)
add_library(ballmouse_cli STATIC ${BALLMOUSE_CLI_SOURCES} ${version_source})
add_dependencies(ballmouse_cli ballmouse_version_info)
target_include_directories(ballmouse_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_cli PUBLIC CLI11::CLI11)

file(GLOB BALLMOUSE_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLMOUSE_TOOL_SOURCES ${BALLMOUSE_CLI_SOURCES})
add_executable(ballmouse ${BALLMOUSE_TOOL_SOURCES})
target_link_libraries(ballmouse PRIVATE ballmouse_emulator ballmouse_protocol ballmouse_common
                      ballmouse_cli nlohmann_json::nlohmann_json CLI11::CLI11)
if(TARGET ballmouse_input)
  target_link_libraries(ballmouse PRIVATE ballmouse_serve ballmouse_input PkgConfig::HIDAPI)
endif()
