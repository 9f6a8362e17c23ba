# The OpenGL 3.3 core layer of the sculptor: the 3D view of a session, and screenshots.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)

file(GLOB BALLMOUSE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ballmouse_render STATIC ${BALLMOUSE_RENDER_SOURCES})
target_include_directories(ballmouse_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_render PUBLIC ballmouse_sculpt glm::glm PkgConfig::EPOXY
                      PRIVATE PkgConfig::STB)
