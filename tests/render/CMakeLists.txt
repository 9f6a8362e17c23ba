# The renderer's tests, registered as render.<Suite>.<Case>. They draw with OpenGL, so each
# program runs under its own X server: xvfb-run is the launcher of the test commands (and of
# the test discovery at build time).
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # stb_image, to read written PNGs back
# Without it the configuration fails (scripts/setup.sh installs it): a test never vanishes.
find_program(XVFB_RUN xvfb-run REQUIRED)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ballmouse_render glfw PkgConfig::STB GTest::gtest GTest::gtest_main)
  set_target_properties(
    ${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                       CROSSCOMPILING_EMULATOR "${XVFB_RUN};-a;-s;-screen 0 1280x720x24")
  gtest_discover_tests(${name} TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS render)
endforeach()
