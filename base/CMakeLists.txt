# dvp_base: the header-only helpers every layer shares (DESIGN.md): one-line input
# errors, control-character escaping, whole-file reads, atomic writes, TOML parsing.
add_library(dvp_base INTERFACE)
add_library(dvp::base ALIAS dvp_base)
target_include_directories(dvp_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_base INTERFACE fmt::fmt)
