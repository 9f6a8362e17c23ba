find_package(GTest REQUIRED)
include(GoogleTest)

# ballmouse_add_gtests(<folder> LIBS <libraries...>): one test program per <name>_test.cpp in
# the folder, each registered case by case with CTest as "<folder>.<Suite>.<Case>".
function(ballmouse_add_gtests folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    gtest_discover_tests(${name} TEST_PREFIX "${folder}." DISCOVERY_TIMEOUT 30
                         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES LABELS ${folder})
  endforeach()
endfunction()

ballmouse_add_gtests(protocol LIBS ballmouse_protocol)
ballmouse_add_gtests(emulator LIBS ballmouse_emulator ballmouse_protocol)
add_subdirectory(firmware)
if(TARGET ballmouse_input)
  add_subdirectory(input)
endif()

add_subdirectory(system)
add_subdirectory(fuzz)
add_subdirectory(style)
if(TARGET ballmouse_sculpt)
  add_subdirectory(sculpt)
endif()
