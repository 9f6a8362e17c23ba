# ballmouse-sculpt: the sculptor. For now the headless path (replay a session log, save the
# result); the interactive window joins main.cpp as a second path.
file(GLOB BALLMOUSE_SCULPT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ballmouse-sculpt ${BALLMOUSE_SCULPT_APP_SOURCES})
target_link_libraries(ballmouse-sculpt PRIVATE ballmouse_sculpt CLI11::CLI11)
