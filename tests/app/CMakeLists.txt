# ballmouse-sculpt's window as a user runs it, under Xvfb (Mesa's llvmpipe): scripted replays
# through the GUI path against the headless path, screenshots, the demo, the recovery file,
# the panels' settings file, and the window driven by hand with xdotool.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Without it the configuration fails (scripts/setup.sh installs it): a test never vanishes.
find_program(XVFB_RUN xvfb-run REQUIRED)
set(window_tests replay_gui recovery recovery_faults view_settings settings panel_clicks
                 redraw_after_input key_chords)

foreach(name IN LISTS window_tests)
  add_test(NAME app.${name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.py
                   --program $<TARGET_FILE:ballmouse-sculpt>
                   --data ${PROJECT_SOURCE_DIR}/tests/sculpt/data
                   --demo ${PROJECT_SOURCE_DIR}/host/app/demo/penguin.jsonl
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(app.${name} PROPERTIES LABELS app TIMEOUT 180)
endforeach()

# With `ballmouse emulate` on a pty: serial_device reads it through `ballmouse-sculpt --serial`
# for every model; real_hands drives the window with real X input (xdotool) while the emulated
# Spaceball turns the object, answers the restore offer by its button, and replays the session
# log headless to the same mesh.
foreach(name IN ITEMS serial_device real_hands)
  add_test(NAME app.${name}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.py
                   --program $<TARGET_FILE:ballmouse-sculpt>
                   --ballmouse $<TARGET_FILE:ballmouse>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(app.${name} PROPERTIES LABELS app TIMEOUT 300)
endforeach()

# A steady push through the emulated device turns the object by value × time: the session log
# of `ballmouse-sculpt --serial`, replayed headless by replay_node_probe, which prints N.
add_executable(replay_node_probe replay_node_probe.cpp)
target_link_libraries(replay_node_probe PRIVATE ballmouse_sculpt)
set_target_properties(replay_node_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME app.motion_rate
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
                 ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/motion_rate_test.py
                 --program $<TARGET_FILE:ballmouse-sculpt> --ballmouse $<TARGET_FILE:ballmouse>
                 --probe $<TARGET_FILE:replay_node_probe>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/motion_rate)
set_tests_properties(app.motion_rate PROPERTIES LABELS app TIMEOUT 180)

# The parts of the window's code that need no display, case by case as app.<Suite>.<Case>.
add_executable(sculptor_parts_test sculptor_parts_test.cpp)
target_link_libraries(sculptor_parts_test PRIVATE ballmouse_sculptor GTest::gtest GTest::gtest_main)
set_target_properties(sculptor_parts_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(sculptor_parts_test TEST_PREFIX "app." DISCOVERY_TIMEOUT 30
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS app)
