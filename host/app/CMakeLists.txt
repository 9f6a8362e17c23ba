# ballmouse-sculpt: the sculptor. The headless path (replay a session log, save the result) and,
# with BALLMOUSE_GUI, the window; render/ is the OpenGL layer under it and ui/ its interface.
if(BALLMOUSE_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(BALLMOUSE_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
file(GLOB BALLMOUSE_SCULPT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ballmouse-sculpt ${BALLMOUSE_SCULPT_APP_SOURCES})
target_link_libraries(ballmouse-sculpt PRIVATE ballmouse_sculpt CLI11::CLI11)
