file(GLOB_RECURSE sources
     ${ROOT}/protocol/*.h ${ROOT}/protocol/*.cpp ${ROOT}/firmware/*.h ${ROOT}/firmware/*.cpp
     ${ROOT}/host/*.h ${ROOT}/host/*.cpp ${ROOT}/tests/*.h ${ROOT}/tests/*.cpp
     ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${sources} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "files above are not clang-formatted: run clang-format -i on them")
endif()
