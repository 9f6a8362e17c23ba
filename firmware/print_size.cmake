# Prints "flash N bytes, RAM N bytes" from avr-size --totals of an archive or ELF.
execute_process(COMMAND ${SIZE_TOOL} --totals ${ARCHIVE} OUTPUT_VARIABLE out)
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)[ \t]+[0-9]+[ \t]+[0-9a-f]+[ \t]+\\(TOTALS\\)" m "${out}")
math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
message(STATUS "protocol/ on ATmega32U4 (avr-g++ -Os): flash ${flash} bytes, static RAM ${ram} bytes")
