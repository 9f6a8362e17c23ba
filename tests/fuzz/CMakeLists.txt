# libFuzzer targets, one per tests/fuzz/fuzz_<name>.cpp, built in the clang `sanitize` preset.
# Each is registered as a bounded smoke run (label "fuzz") seeded from tests/corpus/<name>/
# (tests/corpus/serial/ when it has none); a longer run is scripts/fuzz.sh. Every library is
# built with coverage instrumentation in this preset (the top-level -fsanitize=fuzzer-no-link),
# so the fuzzers see the branches of the code they feed.
if(NOT BALLMOUSE_FUZZ)
  return()
endif()

set(BALLMOUSE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs inside ctest")

# What a target links besides protocol/: one row per target that needs more.
set(fuzz_libraries
    "hid_descriptor_parser ballmouse_input"
    "read_obj ballmouse_sculpt"
    "read_off ballmouse_sculpt"
    "read_ply ballmouse_sculpt"
    "read_stl ballmouse_sculpt"
    "session_log ballmouse_sculpt"
    "mapping_file ballmouse_input"
    "emulator_script ballmouse_emulator"
    "usbip_server ballmouse_usbip_bridge")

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

# A target whose library this configuration lacks fails it here rather than going missing.
foreach(row IN LISTS fuzz_libraries)
  separate_arguments(row)
  list(POP_FRONT row name)
  foreach(library IN LISTS row)
    if(NOT TARGET ${library})
      message(FATAL_ERROR "fuzz_${name} needs ${library}: configure with BALLMOUSE_SCULPT, "
                          "BALLMOUSE_FIRMWARE and BALLMOUSE_SYSTEM_TESTS on (the sanitize preset)")
    endif()
  endforeach()
  target_link_libraries(fuzz_${name} PRIVATE ${row})
endforeach()
