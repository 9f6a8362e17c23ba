# Our half of scripts/bench-vs-blender.sh (Blender's half is blender_steps.py):
#   cmake --build build --target ballmouse_steps && scripts/bench-vs-blender.sh
add_executable(ballmouse_steps EXCLUDE_FROM_ALL ballmouse_steps.cpp)
# The sculptor's allocation of large blocks, so that the figures are the sculptor's.
target_link_libraries(ballmouse_steps PRIVATE ballmouse_sculpt ballmouse_large_allocations)
set_target_properties(ballmouse_steps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(bench ballmouse_steps)
