# Writes the text of IN as a C++ raw string returned by dvp::record::detail::default_weights_text().
file(READ ${IN} text)
file(WRITE ${OUT} "// Generated from ${IN}; do not edit.\n#include <string_view>\nnamespace dvp::record::detail {\nstd::string_view default_weights_text() {\n  return R\"dvp_embed(${text})dvp_embed\";\n}\n}  // namespace dvp::record::detail\n")
