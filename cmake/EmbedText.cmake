# Script mode: turn a text file (INPUT) into a C++ source (OUTPUT) defining
# `std::string_view NAMESPACE::FUNCTION()` that returns the file's bytes, so that assets ship
# inside the binary and nothing is looked up at run time. Bytes are written as \x escapes, which
# any content (quotes, backslashes, UTF-8) survives unchanged.
file(READ ${INPUT} hex HEX)
string(LENGTH "${hex}" nchars)
math(EXPR nbytes "${nchars} / 2")
# 32 bytes per line, as adjacent string literals.
set(escaped "")
set(offset 0)
while(offset LESS nchars)
  string(SUBSTRING "${hex}" ${offset} 64 chunk)
  string(REGEX REPLACE "(..)" "\\\\x\\1" chunk "${chunk}")
  if(offset GREATER 0)
    string(APPEND escaped "\"\n  \"")
  endif()
  string(APPEND escaped "${chunk}")
  math(EXPR offset "${offset} + 64")
endwhile()
file(WRITE ${OUTPUT}.tmp
"// Generated from ${SOURCE} by cmake/EmbedText.cmake. Do not edit.
#include <string_view>

namespace ${NAMESPACE} {

std::string_view ${FUNCTION}() {
  static constexpr char kText[] =
  \"${escaped}\";
  return {kText, ${nbytes}};
}

}  // namespace ${NAMESPACE}
")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
