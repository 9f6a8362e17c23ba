# Our half of scripts/bench-vs-blender.sh (Blender's half is blender_steps.py):
#   cmake --build build --target ballmouse_steps && scripts/bench-vs-blender.sh
add_executable(ballmouse_steps EXCLUDE_FROM_ALL ballmouse_steps.cpp)
target_link_libraries(ballmouse_steps PRIVATE ballmouse_sculpt)
set_target_properties(ballmouse_steps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(bench ballmouse_steps)
