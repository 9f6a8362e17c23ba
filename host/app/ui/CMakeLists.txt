# ballmouse_ui: the sculptor's Dear ImGui interface. It only builds ImGui draw lists, so it needs
# no GL context and its tests run without a window; GLFW supplies only the key codes that the
# GLFW backend of ImGui 1.86 writes into io.KeysDown.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
get_target_property(glfw_include_dirs glfw INTERFACE_INCLUDE_DIRECTORIES)

file(GLOB BALLMOUSE_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ballmouse_ui STATIC ${BALLMOUSE_UI_SOURCES})
target_include_directories(ballmouse_ui PUBLIC ${PROJECT_SOURCE_DIR})
if(glfw_include_dirs)
  target_include_directories(ballmouse_ui PUBLIC ${glfw_include_dirs})
endif()
target_link_libraries(ballmouse_ui PUBLIC PkgConfig::IMGUI ballmouse_sculpt)
