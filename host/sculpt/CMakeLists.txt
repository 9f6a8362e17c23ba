# The sculpt core: mesh and files, primitives, the transformation chain, picking and sweep
# selection, local deformation, topology edits, undo and the session log. No window or GL
# dependency, so every operation runs and is tested headless.
find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)

file(GLOB BALLMOUSE_SCULPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ballmouse_sculpt STATIC ${BALLMOUSE_SCULPT_SOURCES})
target_include_directories(ballmouse_sculpt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballmouse_sculpt PUBLIC OpenMeshCore glm::glm nlohmann_json::nlohmann_json
                      ballmouse_protocol ballmouse_common Threads::Threads)
# The core never reads errno after a math function; without this the compiler must keep a
# library call around every sqrt and cannot vectorise the deformation and normal loops.
target_compile_options(ballmouse_sculpt PRIVATE -fno-math-errno)
# GCC 12 reports a bogus -Wrestrict inside std::string concatenation at -O3 (GCC bug 105329);
# PUBLIC so that the app, tests and benchmarks built on this library stay -Werror clean too.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ballmouse_sculpt PUBLIC -Wno-restrict)
endif()
