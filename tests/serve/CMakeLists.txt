# `ballmouse serve` run as a user types it, where there is no uhid (its gtests are registered by
# tests/CMakeLists.txt; the kernel test is tests/system/linux-usb's).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME serve.cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/serve_cli_test.py
                 --ballmouse $<TARGET_FILE:ballmouse>)
set_tests_properties(serve.cli PROPERTIES LABELS serve TIMEOUT 120)
