# The real Linux USB and HID stack against the bridge firmware (docs/testing.md §6): the
# simulated bridge served over USB/IP, a stock Debian kernel booted in QEMU that imports it
# through vhci-hcd, and in that guest evdev, our own HID reader and spacenavd. The kernel is
# fetched from Debian at test time into a cache outside the build tree.

add_library(ballmouse_usbip_bridge STATIC imported_bridge.cpp usbip_wire.cpp)
target_link_libraries(ballmouse_usbip_bridge PUBLIC ballmouse_firmware_harness)

find_package(CLI11 REQUIRED)
add_executable(linux_usb_bridge_server usbip_server.cpp)
target_link_libraries(linux_usb_bridge_server PRIVATE ballmouse_usbip_bridge CLI11::CLI11)
set_target_properties(linux_usb_bridge_server
  PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The device side alone, URB by URB, with no kernel: "linux-usb.ImportedBridgeTest.<Case>".
add_executable(imported_bridge_test imported_bridge_test.cpp)
target_link_libraries(imported_bridge_test PRIVATE ballmouse_usbip_bridge GTest::gtest
                      GTest::gtest_main)
set_target_properties(imported_bridge_test
  PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(imported_bridge_test TEST_PREFIX "linux-usb." DISCOVERY_TIMEOUT 30
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS linux-usb TIMEOUT 60
                                REQUIRED_FILES ${CMAKE_BINARY_DIR}/firmware/ballmouse-bridge.elf)

# The guest has no C library of its own: its small helpers are linked statically.
foreach(helper IN ITEMS attach evdev_dump)
  add_executable(linux_usb_${helper} guest/${helper}.c)
  # Run in the guest, not here: no sanitizer runtime links statically.
  target_compile_options(linux_usb_${helper} PRIVATE -fno-sanitize=all)
  target_link_options(linux_usb_${helper} PRIVATE -static -fno-sanitize=all)
  set_target_properties(linux_usb_${helper}
    PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/linux-usb-guest)
endforeach()

# The guest's checks, each a PASS or FAIL line, then a summary of those that ran. About 45 s here
# with the kernel cached, 65 s when it is fetched; it fails, never skips, without QEMU or the
# kernel. The limit leaves room for the first fetch of the 71 MB kernel package from a slow
# mirror (about 250 kB/s) on top of the run.
add_test(NAME linux-usb.qemu_guest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/linux_usb_test.py
                 --server $<TARGET_FILE:linux_usb_bridge_server>
                 --attach $<TARGET_FILE:linux_usb_attach>
                 --evdev-dump $<TARGET_FILE:linux_usb_evdev_dump>
                 --ballmouse $<TARGET_FILE:ballmouse>
                 --spnav-client $<TARGET_FILE:spnav_client>
                 --init ${CMAKE_CURRENT_SOURCE_DIR}/guest/init.sh
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(linux-usb.qemu_guest PROPERTIES LABELS linux-usb TIMEOUT 600)

# `ballmouse serve` through uhid in the same kernel: ttyS1 of the guest is fed by `ballmouse
# emulate` here (docs/testing.md §6.11). 64 to 75 s here with the kernel cached.
add_test(NAME uhid.qemu_guest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/uhid_test.py
                 --ballmouse $<TARGET_FILE:ballmouse>
                 --evdev-dump $<TARGET_FILE:linux_usb_evdev_dump>
                 --spnav-client $<TARGET_FILE:spnav_client>
                 --init ${CMAKE_CURRENT_SOURCE_DIR}/guest/uhid_init.sh
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/uhid-work)
# The limit, like the other guest's, leaves room for a first kernel download on a slow mirror.
set_tests_properties(uhid.qemu_guest PROPERTIES LABELS uhid TIMEOUT 600)
# One guest at a time: both are CPU-bound in QEMU's TCG, and their timings are reported.
set_tests_properties(linux-usb.qemu_guest uhid.qemu_guest PROPERTIES RESOURCE_LOCK qemu_guest)
