# cmake -DNAME=kName -DINPUT=file -DOUTPUT=file.cpp -DHEADER=dir/header.h -P embed_text.cmake
# writes OUTPUT, a C++ file that defines `const std::string_view NAME` (declared in HEADER)
# as INPUT's bytes, in a raw string literal.
file(READ "${INPUT}" text)
set(delimiter WALK)
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains )${delimiter}\", which would end the raw string")
endif()
file(WRITE "${OUTPUT}"
  "// Generated from ${INPUT} by embed_text.cmake; edit that file instead.\n"
  "#include \"${HEADER}\"\n\n"
  "namespace walk {\n\n"
  "const std::string_view ${NAME} = R\"${delimiter}(${text})${delimiter}\";\n\n"
  "}  // namespace walk\n")
