# The time from a 6-DOF event's arrival to the buffer swap that shows it, through the whole
# sculptor (a fake device on the input thread, the main loop, the renderer). Needs a display:
#   cmake --build build --target app_latency_bench
#   xvfb-run -a -s '-screen 0 1280x720x24' build/bench/app_latency_bench
add_executable(app_latency_bench EXCLUDE_FROM_ALL app_latency_bench.cpp)
target_link_libraries(app_latency_bench PRIVATE ballmouse_sculptor)
set_target_properties(app_latency_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(bench app_latency_bench)
