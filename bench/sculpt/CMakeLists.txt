# The sculpt core's performance targets (issue 5), on a 1M-vertex icosphere:
#   cmake --build build --target bench && build/bench/sculpt_bench
if(benchmark_FOUND AND TARGET ballmouse_sculpt)
  add_executable(sculpt_bench EXCLUDE_FROM_ALL sculpt_bench.cpp)
  target_link_libraries(sculpt_bench PRIVATE ballmouse_sculpt benchmark::benchmark)
  set_target_properties(sculpt_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_dependencies(bench sculpt_bench)
endif()

# Each interactive step within one 60 Hz frame (issue 15), timed through the session at 100k
# and 1M vertices: build/bench/sculpt_step_bench (options in sculpt_step_bench.cpp).
if(TARGET ballmouse_sculpt)
  add_executable(sculpt_step_bench EXCLUDE_FROM_ALL sculpt_step_bench.cpp)
  target_link_libraries(sculpt_step_bench PRIVATE ballmouse_sculpt)
  set_target_properties(sculpt_step_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                     ${CMAKE_BINARY_DIR}/bench)
  add_dependencies(bench sculpt_step_bench)
endif()
