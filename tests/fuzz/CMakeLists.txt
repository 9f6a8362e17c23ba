# libFuzzer targets, one per tests/fuzz/fuzz_<name>.cpp, built in the clang `sanitize` preset.
# Each is registered as a bounded smoke run (label "fuzz") seeded from tests/corpus/; a longer
# run is scripts/fuzz.sh.
if(NOT BALLMOUSE_FUZZ)
  return()
endif()

set(BALLMOUSE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs inside ctest")

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS fuzz_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ballmouse_protocol)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)

  string(REGEX REPLACE "^fuzz_" "" corpus ${name})
  if(NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/corpus/${corpus})
    set(corpus serial)
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}>
                   -DSEEDS=${PROJECT_SOURCE_DIR}/tests/corpus/${corpus}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/runs/${name}
                   -DSECONDS=${BALLMOUSE_FUZZ_SECONDS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endforeach()

# The host's HID report-descriptor parser needs only the standard library and protocol/.
if(TARGET fuzz_hid_descriptor_parser)
  target_sources(fuzz_hid_descriptor_parser PRIVATE
    ${PROJECT_SOURCE_DIR}/host/input/hid_descriptor_parser.cpp
    ${PROJECT_SOURCE_DIR}/host/input/hid_layout.cpp
    ${PROJECT_SOURCE_DIR}/host/input/hid_report_decoder.cpp)
endif()
