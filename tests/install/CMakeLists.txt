# The man pages and completion against the programs' --help, `cmake --install` into a temporary
# prefix with the installed programs run from there, and the Debian package.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME docs.man_and_completion
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py
                 --ballmouse $<TARGET_FILE:ballmouse> --sculpt $<TARGET_FILE:ballmouse-sculpt>
                 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.man_and_completion PROPERTIES LABELS docs TIMEOUT 120)

foreach(test IN ITEMS install_prefix package)
  add_test(NAME install.${test}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py
                   --build ${CMAKE_BINARY_DIR} --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.${test} PROPERTIES LABELS install TIMEOUT 180)
endforeach()
# Both install the same build tree's files; one at a time keeps their timings honest.
set_tests_properties(install.install_prefix install.package PROPERTIES RESOURCE_LOCK install)
