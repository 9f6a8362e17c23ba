# Frame time of the 3D view on this machine's GPU (llvmpipe under Xvfb here) while a
# deformation runs, at 100k and 1M triangles:
#   cmake --build build --target render_bench
#   xvfb-run -a -s '-screen 0 1280x720x24' build/bench/render_bench
if(benchmark_FOUND)
  find_package(glfw3 REQUIRED)
  add_executable(render_bench EXCLUDE_FROM_ALL render_bench.cpp)
  target_link_libraries(render_bench PRIVATE ballmouse_render glfw benchmark::benchmark)
  set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_dependencies(bench render_bench)
endif()
