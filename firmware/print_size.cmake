# Prints the flash and static RAM that an AVR archive or ELF takes, from `avr-size -A`.
# -DSIZE_TOOL=avr-size -DARCHIVE=<file> [-DLABEL=<text>]
#
# Sections are summed by name, so the per-function sections of -ffunction-sections count:
#   .text*, .progmem*          flash
#   .data*, .rodata*           flash and RAM: avr-gcc copies constant tables into RAM at start-up
#                              unless they are PROGMEM (the linker script puts .rodata in .data)
#   .bss*, .noinit*            RAM
execute_process(COMMAND ${SIZE_TOOL} -A ${ARCHIVE} OUTPUT_VARIABLE out RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${SIZE_TOOL} -A ${ARCHIVE} failed")
endif()
set(flash 0)
set(ram 0)
string(REPLACE "\n" ";" lines "${out}")
foreach(line IN LISTS lines)
  if(line MATCHES "^(\\.[A-Za-z_.0-9$]+)[ \t]+([0-9]+)")
    set(name ${CMAKE_MATCH_1})
    set(size ${CMAKE_MATCH_2})
    if(name MATCHES "^\\.(text|progmem)")
      math(EXPR flash "${flash} + ${size}")
    elseif(name MATCHES "^\\.(data|rodata)")
      math(EXPR flash "${flash} + ${size}")
      math(EXPR ram "${ram} + ${size}")
    elseif(name MATCHES "^\\.(bss|noinit)")
      math(EXPR ram "${ram} + ${size}")
    endif()
  endif()
endforeach()
if(NOT LABEL)
  set(LABEL "protocol/ on ATmega32U4 (avr-g++ -Os)")
endif()
message(STATUS "${LABEL}: flash ${flash} bytes, static RAM ${ram} bytes")
