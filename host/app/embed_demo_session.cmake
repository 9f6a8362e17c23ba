# Writes OUTPUT, a C++ source defining demo_session_log() as the bytes of INPUT.
file(READ ${INPUT} bytes HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," characters "${bytes}")
file(WRITE ${OUTPUT}
     "// Generated from ${INPUT} by embed_demo_session.cmake.\n"
     "#include \"host/app/demo_session.h\"\n\n"
     "namespace ballmouse::app {\nnamespace {\n"
     "constexpr char kLog[] = {${characters}};\n"
     "}  // namespace\n\n"
     "std::string_view demo_session_log() { return {kLog, sizeof kLog}; }\n\n"
     "}  // namespace ballmouse::app\n")
