# What `cmake --install` puts under the prefix, and the Debian package `cpack -G DEB` makes of
# it: the two programs, their man pages and bash completion, the udev rules, the systemd unit of
# `ballmouse serve` with its group, the sculptor's desktop entry and icon, and the documentation. Test programs install nothing.
include(GNUInstallDirs)

set(BALLMOUSE_UDEV_RULES_DIR lib/udev/rules.d
    CACHE STRING "Where the udev rule goes, relative to the prefix (udev reads /usr/lib and /usr/local/lib)")
set(BALLMOUSE_SYSTEMD_UNIT_DIR lib/systemd/system
    CACHE STRING "Where the systemd unit goes, relative to the prefix")
set(BALLMOUSE_SYSUSERS_DIR lib/sysusers.d
    CACHE STRING "Where the group of /dev/uhid is declared, relative to the prefix")
set(BALLMOUSE_PACKAGE_MAINTAINER "The ballmouse developers <maintainers@ballmouse.invalid>"
    CACHE STRING "Maintainer field of the Debian package")
set(BALLMOUSE_HOMEPAGE "" CACHE STRING "Homepage field of the Debian package (left out when empty)")

set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(packaging ${PROJECT_SOURCE_DIR}/packaging)
set(doc_build ${CMAKE_BINARY_DIR}/doc)
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/ballmouse)

# Debian wants man pages and the changelog compressed, without a timestamp in the gzip header.
find_program(GZIP gzip REQUIRED)
set(compressed)
foreach(source IN ITEMS ${PROJECT_SOURCE_DIR}/docs/man/ballmouse.1
                        ${PROJECT_SOURCE_DIR}/docs/man/ballmouse-sculpt.1 ${packaging}/changelog)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${doc_build}/${name}.gz
                     COMMAND ${GZIP} -9nc ${source} > ${doc_build}/${name}.gz
                     DEPENDS ${source} COMMENT "Compressing ${name}")
  list(APPEND compressed ${doc_build}/${name}.gz)
endforeach()
add_custom_target(ballmouse_compressed_docs ALL DEPENDS ${compressed})

# The copyright file in Debian's machine-readable format, its licence text taken from LICENSE.
file(STRINGS ${PROJECT_SOURCE_DIR}/LICENSE license_lines)
list(FILTER license_lines EXCLUDE REGEX "^MIT License$")
list(POP_FRONT license_lines first_line)
while(first_line STREQUAL "")
  list(POP_FRONT license_lines first_line)
endwhile()
string(REGEX REPLACE "^Copyright \\(c\\) " "" copyright_holder "${first_line}")
set(license_body)
foreach(line IN LISTS license_lines)
  if(line STREQUAL "")
    if(license_body)
      string(APPEND license_body " .\n")
    endif()
  else()
    string(APPEND license_body " ${line}\n")
  endif()
endforeach()
string(REGEX REPLACE " \\.\n$" "" license_body "${license_body}")
set(copyright_source)
if(BALLMOUSE_HOMEPAGE)
  set(copyright_source "Source: ${BALLMOUSE_HOMEPAGE}\n")
endif()
file(CONFIGURE OUTPUT ${doc_build}/copyright CONTENT
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: ballmouse
${copyright_source}
Files: *
Copyright: ${copyright_holder}
License: Expat

License: Expat
${license_body}")

# Each program with its man page and completion; the sculptor with its desktop entry and icon.
set(programs ballmouse)
if(TARGET ballmouse-sculpt)
  list(APPEND programs ballmouse-sculpt)
  install(FILES ${packaging}/ballmouse-sculpt.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${packaging}/ballmouse-sculpt.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
foreach(program IN LISTS programs)
  # Debian's hardening: every symbol bound at start, so the whole relocation table is read-only.
  target_link_options(${program} PRIVATE LINKER:-z,now)
  install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${doc_build}/${program}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${PROJECT_SOURCE_DIR}/host/completion/${program}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/host/udev/70-ballmouse.rules
              ${PROJECT_SOURCE_DIR}/host/udev/71-ballmouse-serve.rules
        DESTINATION ${BALLMOUSE_UDEV_RULES_DIR})
configure_file(${packaging}/ballmouse-serve@.service.in ${doc_build}/ballmouse-serve@.service @ONLY)
install(FILES ${doc_build}/ballmouse-serve@.service DESTINATION ${BALLMOUSE_SYSTEMD_UNIT_DIR})
install(FILES ${packaging}/ballmouse-sysusers.conf DESTINATION ${BALLMOUSE_SYSUSERS_DIR}
        RENAME ballmouse.conf)

# The documentation: README, every page under docs/ and its images, whichever exist.
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${doc_build}/copyright ${doc_build}/changelog.gz
        DESTINATION ${doc_dir})
file(GLOB_RECURSE pages CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/docs
     ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/images/*.png)
foreach(page IN LISTS pages)
  get_filename_component(folder ${page} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/${page} DESTINATION ${doc_dir}/docs/${folder})
endforeach()

set(CPACK_PACKAGE_NAME ballmouse)
set(CPACK_PACKAGE_VENDOR "The ballmouse developers")
set(CPACK_PACKAGE_CONTACT "${BALLMOUSE_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "vintage serial 6-DOF controllers and a two-handed sculptor")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${BALLMOUSE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION utils)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
if(BALLMOUSE_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${BALLMOUSE_HOMEPAGE}")
endif()
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"ballmouse brings serial six-degree-of-freedom controllers (Spaceball 2003,
3003, 4000 FLX and 5000, Magellan/SpaceMouse, SpaceOrb 360) to modern PCs.
The ballmouse tool decodes their serial protocols, emulates them on a
pseudo-terminal, monitors and records HID and serial devices and configures
the ballmouse USB bridge. ballmouse-sculpt is the Ball and Mouse sculptor:
the 6-DOF device turns the mesh in one hand while the mouse edits it with
the other.")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${packaging}/postinst ${packaging}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
