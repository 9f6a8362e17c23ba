# ballmouse-sculpt: the sculptor. The headless path (replay a session log, save the result) and,
# with BALLMOUSE_GUI, the window; render/ is the OpenGL layer under it and ui/ its interface.
if(BALLMOUSE_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()

# Blocks of 8 MiB or more in huge pages (large_allocations.cpp): objects, so that the sculptor
# and the benchmarks that time it link them, and no library imposes them on its users.
add_library(ballmouse_large_allocations OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/large_allocations.cpp)

# The command line and the headless path build everywhere; the window's sources only with
# BALLMOUSE_GUI, and without it no_window.cpp says so to whoever asks for the window.
set(BALLMOUSE_SCULPT_HEADLESS_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/headless.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/replay_timings.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sculptor_options.cpp)
file(GLOB BALLMOUSE_SCULPT_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLMOUSE_SCULPT_GUI_SOURCES ${BALLMOUSE_SCULPT_HEADLESS_SOURCES}
     ${CMAKE_CURRENT_SOURCE_DIR}/no_window.cpp ${CMAKE_CURRENT_SOURCE_DIR}/large_allocations.cpp)

if(NOT BALLMOUSE_GUI)
  add_executable(ballmouse-sculpt ${BALLMOUSE_SCULPT_HEADLESS_SOURCES}
                                  ${CMAKE_CURRENT_SOURCE_DIR}/no_window.cpp)
  target_link_libraries(ballmouse-sculpt PRIVATE ballmouse_sculpt ballmouse_input ballmouse_cli
                                                 ballmouse_large_allocations)
  return()
endif()

# The bundled demo session, compiled in so that --demo needs no installed data file.
set(BALLMOUSE_DEMO_LOG ${CMAKE_CURRENT_SOURCE_DIR}/demo/penguin.jsonl)
set(BALLMOUSE_DEMO_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/demo_session_data.cpp)
add_custom_command(
  OUTPUT ${BALLMOUSE_DEMO_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${BALLMOUSE_DEMO_LOG} -DOUTPUT=${BALLMOUSE_DEMO_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_demo_session.cmake
  DEPENDS ${BALLMOUSE_DEMO_LOG} ${CMAKE_CURRENT_SOURCE_DIR}/embed_demo_session.cmake
  COMMENT "Embedding the demo session log")

find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Threads REQUIRED)

# The window's code is a library, so the input-latency benchmark can drive it with a fake device.
add_library(ballmouse_sculptor STATIC ${BALLMOUSE_SCULPT_GUI_SOURCES} ${BALLMOUSE_DEMO_SOURCE})
target_include_directories(ballmouse_sculptor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_sculptor
  PUBLIC ballmouse_render ballmouse_ui ballmouse_input ballmouse_sculpt ballmouse_cli
  PRIVATE PkgConfig::HIDAPI glfw PkgConfig::EPOXY PkgConfig::IMGUI Threads::Threads)

add_executable(ballmouse-sculpt ${BALLMOUSE_SCULPT_HEADLESS_SOURCES})
target_link_libraries(ballmouse-sculpt PRIVATE ballmouse_sculptor ballmouse_large_allocations)
