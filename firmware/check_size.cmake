# Prints the flash (text + data) and static RAM (data + bss) of the firmware ELF and fails when
# either passes its limit. Run with -DSIZE_TOOL, -DELF, -DFLASH_LIMIT and -DRAM_LIMIT.
execute_process(COMMAND ${SIZE_TOOL} ${ELF} OUTPUT_VARIABLE out RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${SIZE_TOOL} failed on ${ELF}")
endif()
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" m "${out}")
math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
get_filename_component(name ${ELF} NAME_WE)
message(STATUS "${name} on ATmega32U4: flash ${flash} of ${FLASH_LIMIT} bytes, "
               "static RAM ${ram} of ${RAM_LIMIT} bytes")
if(flash GREATER FLASH_LIMIT)
  message(FATAL_ERROR "flash ${flash} bytes is over the ${FLASH_LIMIT}-byte limit")
endif()
if(ram GREATER RAM_LIMIT)
  message(FATAL_ERROR "static RAM ${ram} bytes is over the ${RAM_LIMIT}-byte limit")
endif()
