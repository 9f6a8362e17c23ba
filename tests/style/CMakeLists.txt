# Every C++ source is formatted by the root .clang-format.
# Without it the configuration fails (scripts/setup.sh installs it): the test never vanishes.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME style.clang-format
         COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(style.clang-format PROPERTIES LABELS style)
