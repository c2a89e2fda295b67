# cmake -DOUT=<header> -DFILES="a.json|b.json" -P EmbedExamples.cmake
# Writes a header with every example project as a raw string literal, so that the core (which has
# no Qt resources) carries the default project and the examples.
string(REPLACE "|" ";" FILES "${FILES}")
set(body "#pragma once\n// Generated from resources/examples by cmake/EmbedExamples.cmake.\n")
string(APPEND body "#include <string_view>\n#include <utility>\n\n")
string(APPEND body "namespace flexteach::io::detail {\n")
string(APPEND body "inline constexpr std::pair<std::string_view, std::string_view> kEmbeddedExamples[] = {\n")
foreach(f IN LISTS FILES)
  file(READ ${f} content)
  get_filename_component(name ${f} NAME)
  string(APPEND body "  {\"${name}\", R\"flexteach_json(${content})flexteach_json\"},\n")
endforeach()
string(APPEND body "};\n}  // namespace flexteach::io::detail\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
