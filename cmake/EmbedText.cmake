# cmake -DINPUT=FILE -DOUTPUT=FILE.cpp -DFUNCTION=name -P EmbedText.cmake
# Writes a C++ source defining `const std::string &ompl_portfolio::FUNCTION()` that returns the
# bytes of INPUT. The text is split into raw-string pieces below the 64 KiB literal length
# every compiler must support.
file(READ "${INPUT}" content)
string(LENGTH "${content}" length)
if(length EQUAL 0)
  message(FATAL_ERROR "${INPUT} is empty")
endif()
set(piece_length 16000)
set(pieces "")
set(offset 0)
while(offset LESS length)
  string(SUBSTRING "${content}" ${offset} ${piece_length} piece)
  string(FIND "${piece}" ")embedded\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )embedded\"")
  endif()
  string(APPEND pieces "        R\"embedded(${piece})embedded\",\n")
  math(EXPR offset "${offset} + ${piece_length}")
endwhile()
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/EmbedText.cmake; do not edit.
#include <string>

namespace ompl_portfolio
{
    const std::string &${FUNCTION}()
    {
        static const char *const pieces[] = {
${pieces}        };
        static const std::string text = []
        {
            std::string joined;
            for (const char *piece : pieces)
                joined += piece;
            return joined;
        }();
        return text;
    }
} // namespace ompl_portfolio
")
configure_file("${OUTPUT}.tmp" "${OUTPUT}" COPYONLY) # rewrites only if changed
file(REMOVE "${OUTPUT}.tmp")
