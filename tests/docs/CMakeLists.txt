# The documentation against the repository and the program: every cited Markdown file and
# section exists, the session-log reference covers what the parser knows and its examples
# replay, and the decay-function plots are what the sculptor computes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME docs.citations
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/citations_test.py
                 --root ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.citations PROPERTIES LABELS docs TIMEOUT 60)

if(TARGET ballmouse-sculpt)
  foreach(name IN ITEMS session_log_reference decay_plots)
    add_test(NAME docs.${name}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.py
                     --program $<TARGET_FILE:ballmouse-sculpt> --root ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs.${name} PROPERTIES LABELS docs TIMEOUT 300)
  endforeach()
endif()
