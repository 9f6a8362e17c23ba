# One GoogleTest program per <name>_test.cpp, registered case by case as sculpt.<Suite>.<Case>.
# The replay tests also run the ballmouse-sculpt program itself.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ballmouse_sculpt GTest::gtest GTest::gtest_main)
  target_compile_definitions(
    ${name} PRIVATE BALLMOUSE_SCULPT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                    BALLMOUSE_SCULPT_PROGRAM="$<TARGET_FILE:ballmouse-sculpt>")
  add_dependencies(${name} ballmouse-sculpt)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "sculpt." DISCOVERY_TIMEOUT 30
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS sculpt)
endforeach()

# The program from the user's side: --open, bad mesh files, options a mode would ignore, and
# saves that never shrink a mesh by accident.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME sculpt.cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/sculpt_cli_test.py
                 --program $<TARGET_FILE:ballmouse-sculpt> --workdir ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(sculpt.cli PROPERTIES LABELS sculpt TIMEOUT 120)
